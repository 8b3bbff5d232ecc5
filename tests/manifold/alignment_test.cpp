#include "manifold/alignment.h"

#include <gtest/gtest.h>

#include "manifold/knn.h"
#include "support/embedding_quality.h"
#include "support/synthetic_manifolds.h"

namespace mnk::manifold {
namespace {

struct Flat {
  RowMatrix X, truth;
  IndexMatrix nb;
  std::vector<LocalSpace> spaces;
};

// A flat 2-D patch lifted into R^6: alignment must be exact.
Flat flat_patch(int N, int k, Centering c) {
  test::Rng rng(11);
  Flat f;
  f.truth.resize(N, 2);
  for (int i = 0; i < N; ++i) f.truth.row(i) << 3.0 * rng.uniform(), rng.uniform();
  RowMatrix P(N, 3);
  P << f.truth, RowMatrix::Zero(N, 1);
  f.X = test::embed(P, 6, 5);
  f.nb = knn_exact(f.X, k);
  const Eigen::VectorXd r = reference_weights(c, k);
  for (int i = 0; i < N; ++i) {
    RowMatrix Xn(k, 6);
    for (int j = 0; j < k; ++j) Xn.row(j) = f.X.row(f.nb(i, j));
    f.spaces.push_back(local_space(local_gram_eigen(Xn, r, i), 2, i));
  }
  return f;
}

TEST(Alignment, LTimesParametersGivesOffsetNeighbourhoods) {
  const Flat f = flat_patch(50, 6, Centering::Sample);
  const linalg::SparseMatrix L = alignment_L(f.nb, reference_weights(Centering::Sample, 6));
  const Eigen::MatrixXd SL = f.truth.transpose() * L;  // 2 by kN
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR((SL.col(i * 6 + j) - (f.truth.row(f.nb(i, j)) - f.truth.row(i)).transpose()).norm(), 0.0, 1e-14);
}

TEST(Alignment, MIsABlockOfProjections) {
  const Flat f = flat_patch(40, 6, Centering::Sample);
  const Eigen::MatrixXd M = alignment_M(f.spaces);
  EXPECT_NEAR((M * M - M).norm(), 0.0, 1e-12);
  EXPECT_NEAR((M - M.transpose()).norm(), 0.0, 1e-12);
}

TEST(Alignment, RecoversFlatCoordinatesExactlyForBothCentrings) {
  for (Centering c : {Centering::Sample, Centering::Mean}) {
    const Flat f = flat_patch(200, 8, c);
    const linalg::SparseMatrix A = alignment_L(f.nb, reference_weights(c, 8)) * alignment_M(f.spaces);
    const linalg::SparseMatrix K = A * linalg::SparseMatrix(A.transpose());
    EXPECT_NEAR((K * Eigen::VectorXd::Ones(200)).norm(), 0.0, 1e-10);
    const AlignmentSpectrum spec = alignment_spectrum(K, 2);
    EXPECT_LT(spec.values.maxCoeff(), 1e-10);
    const test::AffineFit fit = test::affine_fit(spec.vectors, f.truth);
    EXPECT_GT(fit.r_squared.minCoeff(), 1.0 - 1e-10);
    EXPECT_NEAR(spec.vectors.colwise().sum().norm(), 0.0, 1e-10);
  }
}

}  // namespace
}  // namespace mnk::manifold
