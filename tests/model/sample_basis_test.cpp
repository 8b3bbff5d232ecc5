#include "model/sample_basis.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/error.h"
#include "support/test_data.h"

namespace mnk::model {
namespace {

// Bodies made from a sphere by 6 random smooth deformations: an exactly 6-dimensional family.
RowMatrixXf family(int n) {
  const TriMesh s = test::icosphere(3, 100.0);
  std::mt19937_64 rng(11);
  auto unit = [&] { return (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0 * 2 - 1; };
  RowMatrixXf X(n, s.V.rows() * 3);
  for (int j = 0; j < n; ++j) {
    double c[6];
    for (double& x : c) x = 20 * unit();
    for (Eigen::Index v = 0; v < s.V.rows(); ++v) {
      const Eigen::Vector3d p = s.V.row(v);
      const Eigen::Vector3d q = p + Eigen::Vector3d(c[0] + c[3] * p.y() / 100, c[1] + c[4] * p.z() / 100,
                                                    c[2] + c[5] * p.x() * p.x() / 1e4);
      X.row(j).segment<3>(3 * v) = q.cast<float>().transpose();
    }
  }
  return X;
}

TEST(SampleBasis, FindsTheRankOfALowDimensionalFamilyAndMeetsTolerance) {
  const RowMatrixXf X = family(60);
  const SampleBasis b = build_sample_basis(X, {0.01, 50, false});
  EXPECT_LE(b.rank(), 8);  // 6 directions (+ float rounding)
  EXPECT_GE(b.rank(), 6);
  EXPECT_LE(b.max_error_mm, 0.01);
  for (int j : {0, 17, 59}) {
    const MatrixX3d V = b.body(j);
    for (Eigen::Index v = 0; v < V.rows(); v += 97)
      EXPECT_NEAR(V(v, 1), X(j, 3 * v + 1), 0.01);
  }
  const RowMatrixXf BBt = b.basis.matrix() * b.basis.matrix().transpose();
  EXPECT_LT((BBt - RowMatrixXf::Identity(b.rank(), b.rank())).norm(), 1e-4);
}

TEST(SampleBasis, AFloat16BasisKeepsTheRankAndMeasuresItsOwnError) {
  // Coordinates up to ~120 mm: float16 rounding of the basis costs ~0.01-0.02 mm here.
  const RowMatrixXf X = family(60);
  const SampleBasis b = build_sample_basis(X, {0.05, 50, true});
  EXPECT_LE(b.rank(), 8);
  EXPECT_GE(b.rank(), 6);
  EXPECT_LE(b.max_error_mm, 0.05);
  EXPECT_GT(b.max_error_mm, 1e-4);  // the rounding is measured, not hidden
  double worst = 0;
  for (int j = 0; j < 60; ++j) worst = std::max(worst, (b.body(j) - Eigen::Map<const Eigen::Matrix<float, -1, 3, Eigen::RowMajor>>(
                                                                      X.row(j).data(), X.cols() / 3, 3).cast<double>())
                                                           .rowwise().norm().maxCoeff());
  EXPECT_NEAR(worst, b.max_error_mm, 1e-3);
  const RowMatrixXf BBt = b.basis.matrix() * b.basis.matrix().transpose();
  EXPECT_LT((BBt - RowMatrixXf::Identity(b.rank(), b.rank())).norm(), 1e-2);
}

TEST(SampleBasis, MaxRankCapsAndReportsTheErrorReached) {
  const SampleBasis b = build_sample_basis(family(40), {1e-6, 3});
  EXPECT_EQ(b.rank(), 3);
  EXPECT_GT(b.max_error_mm, 1e-6);
}

// The blend is formed in code space (one pass over the basis); it must be the weighted sum of
// the decoded bodies, including weights that do not sum to one.
TEST(SampleBasis, BlendIsTheWeightedSumOfTheBodies) {
  const SampleBasis b = build_sample_basis(family(20), {0.01, 50, false});
  const std::vector<Eigen::Index> samples = {3, 11, 19};
  for (const std::vector<double>& w : {std::vector<double>{0.2, 0.5, 0.3}, std::vector<double>{1.5, -0.25, 0.75}}) {
    MatrixX3d expected = MatrixX3d::Zero(b.vertex_count(), 3);
    for (std::size_t j = 0; j < samples.size(); ++j) expected += w[j] * b.body(samples[j]);
    EXPECT_LT((b.blend(samples, w) - expected).cwiseAbs().maxCoeff(), 1e-3);
  }
  EXPECT_LT((b.blend({7}, {1.0}) - b.body(7)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_THROW(b.blend({3, 11}, {1.0}), InvalidInputError);
  EXPECT_THROW(b.blend({20}, {1.0}), InvalidInputError);
  EXPECT_THROW(b.blend({-1}, {1.0}), InvalidInputError);
}

// Several bodies decoded in one pass over the basis: each is its sample's body, and bit for bit
// the same whatever else is in the batch (the synthesizer's encoding cache relies on it).
TEST(SampleBasis, BodiesInOnePassAreTheBodiesWhateverTheBatch) {
  const SampleBasis b = build_sample_basis(family(20), {0.01, 50, false});
  const std::vector<MatrixX3d> three = b.bodies({4, 9, 15});
  ASSERT_EQ(three.size(), 3u);
  EXPECT_LT((three[1] - b.body(9)).cwiseAbs().maxCoeff(), 1e-3);
  const std::vector<MatrixX3d> alone = b.bodies({9});
  EXPECT_EQ((alone[0] - three[1]).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(b.bodies({}).empty());
  EXPECT_THROW(b.bodies({3, 20}), InvalidInputError);
}

TEST(SampleBasis, RejectsBadInput) {
  EXPECT_THROW(build_sample_basis(RowMatrixXf::Zero(1, 9)), InvalidInputError);
  EXPECT_THROW(build_sample_basis(RowMatrixXf::Zero(3, 8)), InvalidInputError);
  RowMatrixXf X = family(5);
  X(2, 7) = NAN;
  EXPECT_THROW(build_sample_basis(X), InvalidInputError);
  EXPECT_THROW(SampleBasis{}.body(0), InvalidInputError);
}

}  // namespace
}  // namespace mnk::model
