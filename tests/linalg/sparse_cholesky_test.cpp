#include "linalg/sparse_cholesky.h"

#include <gtest/gtest.h>

#include <cmath>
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

// A 2-D grid Laplacian (fill-reducing ordering matters) plus a shift.
SparseMatrix shifted_grid_laplacian(int m, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4.0 + shift);
      if (i + 1 < m) t.emplace_back(id(i, j), id(i + 1, j), -1.0), t.emplace_back(id(i + 1, j), id(i, j), -1.0);
      if (j + 1 < m) t.emplace_back(id(i, j), id(i, j + 1), -1.0), t.emplace_back(id(i, j + 1), id(i, j), -1.0);
    }
  SparseMatrix A(m * m, m * m);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

TEST(SparseCholesky, RowSolverMatchesColumnSolves) {
  const SparseMatrix A = shifted_grid_laplacian(30, 0.05);
  SparseCholesky chol;
  chol.compute(A);
  const LdltRowSolver rows = chol.row_solver();
  SolveWorkspace ws;
  for (int k : {1, 3, 5, 9}) {
    const RowMatrixXd B = RowMatrixXd::Random(A.rows(), k);
    Eigen::MatrixXd Xc = B;
    chol.solve_in_place(Xc, ws);
    RowMatrixXd X, scratch;
    rows.solve(B, X, scratch);
    EXPECT_LT((X - Xc).norm(), 1e-12 * Xc.norm()) << k << " columns";
    // In the factor's own order.
    const std::vector<int>& p = rows.permutation();
    RowMatrixXd Bp(B.rows(), k);
    for (Eigen::Index j = 0; j < B.rows(); ++j) Bp.row(j) = B.row(p[static_cast<std::size_t>(j)]);
    RowMatrixXd Xp;
    rows.solve_permuted(Bp, Xp);
    rows.solve_permuted_in_place(Bp);
    EXPECT_EQ((Xp - Bp).cwiseAbs().maxCoeff(), 0.0);
    for (Eigen::Index j = 0; j < B.rows(); ++j)
      EXPECT_LT((Bp.row(j) - X.row(p[static_cast<std::size_t>(j)])).norm(), 1e-12 * (1.0 + X.norm()));
  }
  RowMatrixXd wrong = RowMatrixXd::Ones(5, 2);
  EXPECT_THROW(rows.solve_in_place(wrong), InvalidInputError);
}

// The single-precision solve (a preconditioner) agrees with the double one to float accuracy,
// for padded (3, 9 columns) and unpadded (4) rows.
TEST(SparseCholesky, SinglePrecisionRowSolveIsAccurateToFloatPrecision) {
  const SparseMatrix A = shifted_grid_laplacian(30, 0.05);
  SparseCholesky chol;
  chol.compute(A);
  const LdltRowSolver rows = chol.row_solver();
  SingleRows scratch;
  for (int k : {3, 4, 9}) {
    const RowMatrixXd B = RowMatrixXd::Random(A.rows(), k);
    RowMatrixXd X, Xs;
    rows.solve_permuted(B, X);
    rows.solve_permuted_single(B, Xs, scratch);
    EXPECT_LT((Xs - X).norm(), 1e-5 * X.norm()) << k << " columns";
    EXPECT_GT((Xs - X).norm(), 0.0) << "the solve should really run in single precision";
    EXPECT_EQ(scratch.stride(), (k + 3) / 4 * 4);
    // In place, with the quadratic form sum b^T A^-1 b that a preconditioned CG needs.
    SingleRows in_place;
    in_place.resize(B.rows(), k);
    for (Eigen::Index j = 0; j < B.rows(); ++j)
      for (Eigen::Index c = 0; c < k; ++c) in_place.row(j)[c] = static_cast<float>(B(j, c));
    const double quadratic = rows.solve_permuted_single_in_place(in_place);
    const double expected = B.cwiseProduct(X).sum();
    EXPECT_NEAR(quadratic, expected, 1e-5 * std::abs(expected)) << k << " columns";
    for (Eigen::Index j = 0; j < B.rows(); ++j)
      for (Eigen::Index c = 0; c < k; ++c) ASSERT_EQ(in_place.row(j)[c], static_cast<float>(Xs(j, c)));
  }
  RowMatrixXd wrong = RowMatrixXd::Ones(5, 2), out;
  EXPECT_THROW(rows.solve_permuted_single(wrong, out, scratch), InvalidInputError);
}

}  // namespace
}  // namespace mnk::linalg
