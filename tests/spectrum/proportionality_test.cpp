// Linear proportionality of MDS vs LB along IIC interpolations (the thesis' experiment) and
// along linear vertex blends (see proportionality.h). A short grid of t and k = 30 keeps the
// test quick; bench/spectrum_proportionality_eval runs t = 0, 0.1, ..., 1 at k = 500.
#include <gtest/gtest.h>

#include <cstdio>

#include "spectrum/proportionality.h"
#include "spectrum/spectrum_fixtures.h"

namespace mnk::spectrum {
namespace {

TEST(SpectrumProportionality, MdsIsMoreLinearThanLaplaceBeltramiAlongVertexBlends) {
  const int k = 30;
  const std::vector<double> ts = {0.25, 0.5, 0.75};
  int p = 0;
  for (const auto& [ta, tb] : test::proportionality_pairs()) {
    const TriMesh a = test::makehuman_body_with(ta), b = test::makehuman_body_with(tb);
    const auto mds = test::vertex_blend_proportionality(Kind::MDS, a, b, k, ts);
    const auto lb = test::vertex_blend_proportionality(Kind::LaplaceBeltrami, a, b, k, ts);
    std::printf("[ report ] pair %d, linear vertex blend, k = %d, t = 1/4, 1/2, 3/4: "
                "MDS %.3f%% +- %.3f%%, LB %.3f%% +- %.3f%%\n", ++p, k, 100 * mds.mean, 100 * mds.sd,
                100 * lb.mean, 100 * lb.sd);
    EXPECT_LT(mds.mean, lb.mean) << "pair " << p;
    EXPECT_GT(mds.mean, 1e-6);  // a vertex blend does not interpolate spectra exactly
  }
}

TEST(SpectrumProportionality, MdsIsMoreLinearThanLaplaceBeltramiAlongIicInterpolations) {
  const int k = 30;
  const std::vector<double> ts = {0.25, 0.5, 0.75};
  int p = 0;
  for (const auto& [ta, tb] : test::proportionality_pairs()) {
    const TriMesh a = test::makehuman_body_with(ta), b = test::makehuman_body_with(tb);
    const auto c = test::iic_inbetweens(a, b, ts);
    const auto mds = test::proportionality(Kind::MDS, a, b, k, ts, c);
    const auto lb = test::proportionality(Kind::LaplaceBeltrami, a, b, k, ts, c);
    std::printf("[ report ] pair %d, IIC interpolation, k = %d, t = 1/4, 1/2, 3/4: MDS %.3f%% +- %.3f%%, "
                "LB %.3f%% +- %.3f%%\n", ++p, k, 100 * mds.mean, 100 * mds.sd, 100 * lb.mean, 100 * lb.sd);
    EXPECT_LT(mds.mean, lb.mean) << "pair " << p;
    EXPECT_GT(mds.mean, 1e-6);
  }
}

}  // namespace
}  // namespace mnk::spectrum
