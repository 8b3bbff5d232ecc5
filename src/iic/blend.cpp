#include "iic/blend.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "iic/geometry.h"

namespace mnk::iic {
namespace {

// Weighted blend of n angles a(k) (weights summing to 1) in the chart centred at the input of
// largest weight (ties: the smallest angle), so that the choice does not depend on the order.
template <class Get>
double circular(std::size_t n, const std::vector<double>& w, Get a) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (w[k] > w[best] || (w[k] == w[best] && a(k) < a(best))) best = k;
  const double ref = a(best);
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double d = a(k) - ref;  // inputs lie in [-pi, 2pi): one correction step wraps d into [-pi, pi)
    if (d >= M_PI) d -= 2.0 * M_PI;
    else if (d < -M_PI) d += 2.0 * M_PI;
    sum += w[k] * (d >= M_PI || d < -M_PI ? wrap_pi(d) : d);
  }
  return ref + sum;
}

template <class M>
Coordinates blend_impl(const std::vector<const M*>& sets, const std::vector<double>& w) {
  check_weights(w, sets.size());
  const Eigen::Index ne = sets[0] ? sets[0]->rows() : 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (!sets[k]) throw InvalidInputError("coordinate set " + std::to_string(k) + " is null");
    if (sets[k]->rows() != ne)
      throw InvalidInputError("coordinate set " + std::to_string(k) + " has " + std::to_string(sets[k]->rows()) +
                              " edges, set 0 has " + std::to_string(ne));
    if (!sets[k]->allFinite())
      throw InvalidInputError("coordinate set " + std::to_string(k) + " has non-finite values");
  }
  const std::size_t n = sets.size();
  Coordinates out(ne, 3);
  for (Eigen::Index e = 0; e < ne; ++e) {
    double l = 0;
    for (std::size_t k = 0; k < n; ++k) l += w[k] * static_cast<double>((*sets[k])(e, 0));
    if (!(l > 0))
      throw RangeError("blended length of edge " + std::to_string(e) + " is " + std::to_string(l) +
                       " <= 0: the weights extrapolate too far for a valid triangle");
    out(e, 0) = l;
    out(e, 1) = wrap_pi(circular(n, w, [&](std::size_t k) { return static_cast<double>((*sets[k])(e, 1)); }));
    out(e, 2) = wrap_2pi(circular(n, w, [&](std::size_t k) { return static_cast<double>((*sets[k])(e, 2)); }));
  }
  return out;
}

}  // namespace

void check_weights(const std::vector<double>& w, std::size_t n_sets) {
  if (n_sets == 0) throw InvalidInputError("blend needs at least one coordinate set");
  if (w.size() != n_sets)
    throw InvalidInputError("blend has " + std::to_string(n_sets) + " coordinate sets but " +
                            std::to_string(w.size()) + " weights");
  double s = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (!std::isfinite(w[k])) throw InvalidInputError("blend weight " + std::to_string(k) + " is not finite");
    s += w[k];
  }
  if (std::abs(s - 1.0) > 1e-9)
    throw InvalidInputError("blend weights sum to " + std::to_string(s) + ", they must sum to 1");
}

Coordinates blend(const std::vector<const Coordinates*>& sets, const std::vector<double>& w) {
  return blend_impl(sets, w);
}
Coordinates blend_f32(const std::vector<const CoordinatesF*>& sets, const std::vector<double>& w) {
  return blend_impl(sets, w);
}

double blend_angle(double a, double b, double t) {
  const std::vector<double> w = {1.0 - t, t};
  return circular(2, w, [&](std::size_t k) { return k == 0 ? a : b; });
}

}  // namespace mnk::iic
