#include "linalg/sparse_ldlt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace mnk::linalg {
namespace {

// Path graph Laplacian minus sigma * diag(m): eigenvalues of the pencil are known for m = 1.
SparseMatrix shifted_path(int n, double sigma, const Eigen::VectorXd& m) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    const double deg = (i > 0) + (i + 1 < n);
    t.emplace_back(i, i, deg - sigma * m[i]);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0), t.emplace_back(i + 1, i, -1.0);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

int eigenvalues_below(int n, double sigma) {
  int c = 0;
  for (int k = 0; k < n; ++k) c += 2 - 2 * std::cos(k * M_PI / n) < sigma;
  return c;
}

TEST(SparseLdlt, InertiaCountsEigenvaluesBelowTheShift) {
  const int n = 300;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  SparseLdlt ldlt;
  ldlt.analyze(shifted_path(n, 0.5, ones));
  // Shifts between eigenvalues (1.0 itself is one: k = n/3), reusing one symbolic analysis.
  for (double sigma : {-0.1, 0.013, 0.5, 1.003, 2.5, 3.99}) {
    ldlt.factorize(shifted_path(n, sigma, ones));
    EXPECT_EQ(ldlt.negative_pivots(), eigenvalues_below(n, sigma)) << "sigma " << sigma;
    EXPECT_GT(ldlt.pivot_ratio(), 0.0);
  }
}

TEST(SparseLdlt, SolvesAnIndefiniteSystem) {
  const int n = 200;
  const Eigen::VectorXd m = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  const SparseMatrix A = shifted_path(n, 0.7, m);
  SparseLdlt ldlt;
  ldlt.compute(A);
  EXPECT_GT(ldlt.negative_pivots(), 0);
  EXPECT_LT(ldlt.negative_pivots(), n);
  Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3);
  const Eigen::MatrixXd X = ldlt.solve(B);
  const SparseMatrix Afull = SparseMatrix(A.selfadjointView<Eigen::Upper>());
  EXPECT_LT((Afull * X - B).norm(), 1e-9 * B.norm());
}

TEST(SparseLdlt, SingularMatrixIsASolverError) {
  const int n = 50;
  SparseLdlt ldlt;
  ldlt.analyze(shifted_path(n, 0.0, Eigen::VectorXd::Ones(n)));
  // sigma = 0 is the constant vector's eigenvalue: the last pivot vanishes (up to rounding).
  SparseMatrix A = shifted_path(n, 0.0, Eigen::VectorXd::Ones(n));
  A.coeffRef(0, 0) = 0.0;
  A.coeffRef(0, 1) = 0.0;
  EXPECT_THROW(ldlt.factorize(A), SolverError);
  EXPECT_FALSE(ldlt.factorized());
  EXPECT_THROW(ldlt.negative_pivots(), InternalError);
}

TEST(SparseLdlt, MisuseIsATypedError) {
  SparseLdlt ldlt;
  EXPECT_THROW(ldlt.factorize(shifted_path(5, 0.1, Eigen::VectorXd::Ones(5))), InternalError);
  EXPECT_THROW(ldlt.analyze(SparseMatrix(3, 4)), InvalidInputError);
  ldlt.compute(shifted_path(5, -0.1, Eigen::VectorXd::Ones(5)));
  EXPECT_THROW(ldlt.factorize(shifted_path(6, 0.1, Eigen::VectorXd::Ones(6))), InvalidInputError);
  Eigen::MatrixXd wrong(4, 1);
  EXPECT_THROW(ldlt.solve_in_place(wrong), InvalidInputError);
}

}  // namespace
}  // namespace mnk::linalg
