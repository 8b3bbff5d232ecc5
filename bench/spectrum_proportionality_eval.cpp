// Evaluation (not a timing benchmark): linear proportionality of MDS and LB, thesis Fig. 5.4,
// over t = 0, 0.1, ..., 1 for three body pairs, along IIC interpolations (the thesis'
// experiment) and along linear vertex blends (see tests/spectrum/proportionality.h).
// Run: build/bench/spectrum_proportionality_eval [k = 500]
#include <cstdio>
#include <cstdlib>

#include "spectrum/proportionality.h"
#include "spectrum/spectrum_fixtures.h"

int main(int argc, char** argv) {
  const int k = argc > 1 ? std::atoi(argv[1]) : 500;
  std::vector<double> ts;
  for (int i = 0; i <= 10; ++i) ts.push_back(0.1 * i);
  std::printf("pair | interpolation | MDS mean +- sd (%%) | LB mean +- sd (%%)   [k = %d, t = 0..1 step 0.1]\n", k);
  int p = 0;
  for (const auto& [ta, tb] : mnk::test::proportionality_pairs()) {
    const mnk::TriMesh a = mnk::test::makehuman_body_with(ta), b = mnk::test::makehuman_body_with(tb);
    ++p;
    const std::pair<const char*, std::vector<mnk::MatrixX3d>> runs[] = {
        {"IIC", mnk::test::iic_inbetweens(a, b, ts)}, {"vertex blend", mnk::test::vertex_blend_inbetweens(a, b, ts)}};
    for (const auto& [name, c] : runs) {
      const auto mds = mnk::test::proportionality(mnk::spectrum::Kind::MDS, a, b, k, ts, c);
      const auto lb = mnk::test::proportionality(mnk::spectrum::Kind::LaplaceBeltrami, a, b, k, ts, c);
      std::printf("%d | %s | %.3f +- %.3f | %.3f +- %.3f\n", p, name, 100 * mds.mean, 100 * mds.sd, 100 * lb.mean,
                  100 * lb.sd);
      std::fflush(stdout);
    }
  }
  return 0;
}
