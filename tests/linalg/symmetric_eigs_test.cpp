#include "linalg/symmetric_eigs.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <thread>
#include <vector>

#include "core/error.h"
#include "linalg/sparse_cholesky.h"

namespace mnk::linalg {
namespace {

// Path graph Laplacian: eigenvalues 2 - 2 cos(k pi / n), k = 0..n-1 (Neumann ends).
SparseMatrix path_laplacian(int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i + 1 < n; ++i) {
    t.emplace_back(i, i, 1.0), t.emplace_back(i + 1, i + 1, 1.0);
    t.emplace_back(i, i + 1, -1.0), t.emplace_back(i + 1, i, -1.0);
  }
  SparseMatrix L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  L.makeCompressed();
  return L;
}

TEST(SymmetricEigs, ShiftInvertFindsSmallestOfPathLaplacian) {
  const int n = 400;
  const SparseMatrix L = path_laplacian(n);
  const double sigma = -1e-3;
  SparseMatrix S = L;
  for (int i = 0; i < n; ++i) S.coeffRef(i, i) -= sigma;
  SparseCholesky chol;
  chol.compute(S);
  EigsOptions o;
  o.nev = 8;
  o.want_vectors = true;
  const EigsResult r = eigs_shift_invert(
      n, sigma,
      [&](const double* x, double* y) {
        Eigen::Map<Eigen::VectorXd>(y, n) = chol.solve(Eigen::Map<const Eigen::VectorXd>(x, n));
      },
      LinearOp(), o);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(r.values[k], 2 - 2 * std::cos(k * M_PI / n), 1e-10);
  for (int k = 0; k < 8; ++k)
    EXPECT_LT((L * r.vectors.col(k) - r.values[k] * r.vectors.col(k)).norm(), 1e-8);
}

TEST(SymmetricEigs, GeneralizedProblemWithDiagonalMass) {
  const int n = 300;
  const SparseMatrix L = path_laplacian(n);
  Eigen::VectorXd m = Eigen::VectorXd::LinSpaced(n, 1.0, 3.0);
  const double sigma = -1e-2;
  SparseMatrix S = L;
  for (int i = 0; i < n; ++i) S.coeffRef(i, i) -= sigma * m[i];
  SparseCholesky chol;
  chol.compute(S);
  EigsOptions o;
  o.nev = 5;
  o.want_vectors = true;
  const EigsResult r = eigs_shift_invert(
      n, sigma,
      [&](const double* x, double* y) {
        Eigen::Map<Eigen::VectorXd>(y, n) = chol.solve(Eigen::Map<const Eigen::VectorXd>(x, n));
      },
      [&](const double* x, double* y) {
        Eigen::Map<Eigen::VectorXd>(y, n) = m.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, n));
      },
      o);
  // Compare with a dense generalized solve.
  Eigen::MatrixXd Ld = Eigen::MatrixXd(L);
  Eigen::VectorXd isq = m.cwiseSqrt().cwiseInverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(isq.asDiagonal() * Ld * isq.asDiagonal());
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(r.values[k], dense.eigenvalues()[k], 1e-9);
  // B-orthonormal vectors.
  const Eigen::MatrixXd G = r.vectors.transpose() * m.asDiagonal() * r.vectors;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-8);
}

TEST(SymmetricEigs, RegularModeLargest) {
  const int n = 100;
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, 100.0);
  EigsOptions o;
  o.nev = 3;
  const EigsResult r = eigs_regular(
      n,
      [&](const double* x, double* y) {
        Eigen::Map<Eigen::VectorXd>(y, n) = d.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, n));
      },
      "LA", o);
  EXPECT_NEAR(r.values[2], 100.0, 1e-9);
  EXPECT_NEAR(r.values[0], 98.0, 1e-9);
}

TEST(SymmetricEigs, BadArgumentsAndNonConvergence) {
  EigsOptions o;
  o.nev = 10;
  auto id = [](const double* x, double* y) { std::copy(x, x + 10, y); };
  EXPECT_THROW(eigs_regular(10, id, "LA", o), InvalidInputError);
  EXPECT_THROW(eigs_regular(10, id, "XX", o), InvalidInputError);
  // A spectrum of many equal clusters with one restart cannot converge.
  const int n = 2000;
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, 1.0 + 1e-9 * n);
  o.nev = 20;
  o.max_restarts = 1;
  try {
    eigs_regular(
        n, [&](const double* x, double* y) {
          Eigen::Map<Eigen::VectorXd>(y, n) = d.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, n));
        },
        "SA", o);
    FAIL() << "expected ConvergenceError";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("converged"), std::string::npos);
  }
}

}  // namespace
}  // namespace mnk::linalg

namespace mnk::linalg {
namespace {

// ARPACK keeps its state in Fortran SAVE variables: solves from several threads must not
// overlap (they crashed inside dsapps before the wrapper serialized them).
TEST(SymmetricEigs, SolvesFromSeveralThreadsAgree) {
  const int n = 300;
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, 300.0);
  auto solve = [&] {
    EigsOptions o;
    o.nev = 6;
    return eigs_regular(
        n, [&](const double* x, double* y) {
          Eigen::Map<Eigen::VectorXd>(y, n) = d.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, n));
        },
        "SA", o).values;
  };
  const Eigen::VectorXd expected = solve();
  std::vector<Eigen::VectorXd> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int r = 0; r < 5; ++r) got[t] = solve();
    });
  for (auto& t : threads) t.join();
  for (const auto& g : got) EXPECT_LT((g - expected).norm(), 1e-9);
}

}  // namespace
}  // namespace mnk::linalg
