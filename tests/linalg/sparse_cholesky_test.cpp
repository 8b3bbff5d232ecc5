#include "linalg/sparse_cholesky.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"

namespace mnk::linalg {
namespace {

// 1-D Laplacian plus a diagonal shift: SPD, tridiagonal.
SparseMatrix shifted_path_laplacian(int n, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + shift);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0), t.emplace_back(i + 1, i, -1.0);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

TEST(SparseCholesky, SolvesAndRefactorizesWithSamePattern) {
  SparseCholesky chol;
  SparseMatrix A = shifted_path_laplacian(200, 0.1);
  chol.compute(A);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(200, 3);
  EXPECT_LT((A * chol.solve(B) - B).norm(), 1e-10 * B.norm());
  A = shifted_path_laplacian(200, 5.0);
  chol.factorize(A);  // reuses the analysis
  EXPECT_LT((A * chol.solve(B) - B).norm(), 1e-10 * B.norm());
}

TEST(SparseCholesky, IndefiniteMatrixIsSolverError) {
  SparseCholesky chol;
  const SparseMatrix A = shifted_path_laplacian(50, -3.0);
  chol.analyze(A);
  EXPECT_THROW(chol.factorize(A), SolverError);
  EXPECT_FALSE(chol.factorized());
  EXPECT_THROW(chol.solve(Eigen::MatrixXd::Ones(50, 1)), InternalError);
}

}  // namespace
}  // namespace mnk::linalg
