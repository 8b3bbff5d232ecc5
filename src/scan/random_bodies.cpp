#include "scan/random_bodies.h"

#include <algorithm>
#include <cmath>

namespace mnk::scan {

makehuman::BodyParams random_body_params(const makehuman::BodyModel& model, SplitMix64& rng) {
  auto u = [&] { return rng.centered_unit() + 0.5; };  // [0, 1)
  makehuman::BodyParams p;
  auto& m = p.macro;
  m.gender = rng.below(2) == 0 ? 0.0 : 1.0;
  m.age = makehuman::age_slider_from_years(18.0 + 52.0 * u());
  m.muscle = 0.1 + 0.8 * u();
  m.weight = 0.1 + 0.8 * u();
  m.height = 0.1 + 0.8 * u();
  m.proportions = 0.1 + 0.8 * u();
  // Uniform on the simplex: sorted uniforms' spacings.
  double a = u(), b = u();
  if (a > b) std::swap(a, b);
  m.african = a;
  m.asian = b - a;
  m.caucasian = 1.0 - b;
  p.local.resize(model.local_count());
  for (double& s : p.local) s = u() - 0.5;
  return p;
}

}  // namespace mnk::scan
