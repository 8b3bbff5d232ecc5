#include "manifold/alignment.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

#include "core/error.h"
#include "linalg/symmetric_eigs.h"

namespace mnk::manifold {

using linalg::SparseMatrix;

SparseMatrix alignment_L(const IndexMatrix& neighbors, const Eigen::VectorXd& r) {
  const Eigen::Index N = neighbors.rows(), k = neighbors.cols();
  // Column j of block i: e_{N_i(j)} - (sum_l r_l e_{N_i(l)}), i.e. L_i (I - r e^T).
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(N * k * (k + 1)));
  for (Eigen::Index i = 0; i < N; ++i)
    for (Eigen::Index j = 0; j < k; ++j) {
      const Eigen::Index col = i * k + j;
      t.emplace_back(neighbors(i, j), col, 1.0);
      for (Eigen::Index l = 0; l < k; ++l)
        if (r[l] != 0.0) t.emplace_back(neighbors(i, l), col, -r[l]);
    }
  SparseMatrix L(N, N * k);
  L.setFromTriplets(t.begin(), t.end());
  L.prune(0.0);
  return L;
}

SparseMatrix alignment_M(const std::vector<LocalSpace>& spaces) {
  const Eigen::Index N = static_cast<Eigen::Index>(spaces.size());
  const Eigen::Index k = N ? spaces.front().T.cols() : 0;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(N * k * k));
  for (Eigen::Index i = 0; i < N; ++i) {
    const Eigen::MatrixXd Mi = Eigen::MatrixXd::Identity(k, k) - spaces[static_cast<std::size_t>(i)].T_pinv *
                                                                 spaces[static_cast<std::size_t>(i)].T;
    for (Eigen::Index b = 0; b < k; ++b)
      for (Eigen::Index a = 0; a < k; ++a) t.emplace_back(i * k + a, i * k + b, Mi(a, b));
  }
  SparseMatrix M(N * k, N * k);
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

namespace {

// A start vector off the constants (ARPACK's random start would include them).
Eigen::VectorXd start_vector(int N) {
  Eigen::VectorXd start(N);
  for (int i = 0; i < N; ++i) start[i] = std::sin(1.0 + 9.7236 * i);
  start.array() -= start.mean();
  return start;
}

AlignmentSpectrum to_spectrum(const linalg::EigsResult& res, Eigensolver used) {
  AlignmentSpectrum out;
  out.values = res.values;
  out.vectors = res.vectors;
  out.op_applications = res.op_applications;
  out.used = used;
  return out;
}

// Lanczos, smallest algebraic eigenvalues, of P K P + c (I - P) (P: projector off the
// constants): c = max row sum of |K| >= lambda_max moves the trivial eigenpair to the top of
// the spectrum, where rounding cannot bring it back among the wanted ones.
AlignmentSpectrum solve_lanczos(const SparseMatrix& K, int m, int max_restarts) {
  const int N = static_cast<int>(K.rows());
  const double c = (K.cwiseAbs() * Eigen::VectorXd::Ones(N)).maxCoeff();  // > 0: K is not zero
  Eigen::VectorXd tmp(N);
  auto op = [&](const double* x, double* y) {
    Eigen::Map<const Eigen::VectorXd> xv(x, N);
    const double mean = xv.mean();
    tmp = xv.array() - mean;
    Eigen::Map<Eigen::VectorXd> yv(y, N);
    yv.noalias() = K * tmp;
    yv.array() += c * mean - yv.mean();
  };
  linalg::EigsOptions o;
  o.nev = m;
  o.ncv = std::min(N, std::max(2 * m + 1, 4 * m + 40));  // a wide basis: the wanted end is clustered
  o.tol = 1e-10;
  o.max_restarts = max_restarts;
  o.want_vectors = true;
  const Eigen::VectorXd start = start_vector(N);
  o.start = &start;
  return to_spectrum(linalg::eigs_regular(N, op, "SA", o), Eigensolver::Lanczos);
}

// `chol` holds the analysis of `shifted` = K + delta I.
AlignmentSpectrum solve_shift_invert(const SparseMatrix& shifted, int m, linalg::SparseCholesky& chol, double delta) {
  const int N = static_cast<int>(shifted.rows());
  chol.factorize(shifted);
  // y = P (K + delta I)^{-1} P x: the trivial eigenpair becomes eigenvalue 0 of the operator
  // and never competes with the wanted ones.
  Eigen::VectorXd tmp(N);
  auto op = [&](const double* x, double* y) {
    Eigen::Map<const Eigen::VectorXd> xv(x, N);
    tmp = xv.array() - xv.mean();
    chol.solve_in_place(tmp);
    Eigen::Map<Eigen::VectorXd>(y, N) = tmp.array() - tmp.mean();
  };
  linalg::EigsOptions o;
  o.nev = m;
  o.want_vectors = true;
  const Eigen::VectorXd start = start_vector(N);
  o.start = &start;
  return to_spectrum(linalg::eigs_shift_invert(N, -delta, op, linalg::LinearOp(), o), Eigensolver::ShiftInvert);
}

// All eigenpairs of P K P + c (I - P) at once (same deflation of the constants as Lanczos).
AlignmentSpectrum solve_dense(const SparseMatrix& K, int m) {
  const int N = static_cast<int>(K.rows());
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(N, N) - Eigen::MatrixXd::Constant(N, N, 1.0 / N);
  const double c = (K.cwiseAbs() * Eigen::VectorXd::Ones(N)).maxCoeff();
  const Eigen::MatrixXd D = P * Eigen::MatrixXd(K) * P + c * (Eigen::MatrixXd::Identity(N, N) - P);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(D);
  if (eig.info() != Eigen::Success) throw SolverError("dense eigendecomposition of A A^T failed");
  AlignmentSpectrum out;
  out.values = eig.eigenvalues().head(m);
  out.vectors = eig.eigenvectors().leftCols(m);
  out.used = Eigensolver::Dense;
  return out;
}

}  // namespace

AlignmentSpectrum alignment_spectrum(const SparseMatrix& K, int m, Eigensolver solver) {
  const int N = static_cast<int>(K.rows());
  if (m < 1 || m + 1 >= N)
    throw InvalidInputError("m = " + std::to_string(m) + " parameters need N > m + 1 samples (N = " + std::to_string(N) + ")");
  const double mean_diag = K.diagonal().sum() / N;
  if (!(mean_diag > 0.0)) throw SolverError("the alignment matrix A A^T is zero: every neighbourhood is flat in m dimensions");
  if (solver == Eigensolver::Lanczos) return solve_lanczos(K, m, 3000);
  if (solver == Eigensolver::Dense || (solver == Eigensolver::Auto && N <= kDenseLimit)) return solve_dense(K, m);
  const double delta = 1e-10 * mean_diag;
  SparseMatrix shifted = K;
  for (int i = 0; i < N; ++i) shifted.coeffRef(i, i) += delta;
  linalg::SparseCholesky chol;
  chol.analyze(shifted);
  const double lnz = chol.analyzed_factor_nonzeros();
  if (solver == Eigensolver::Auto && lnz > kDenseFactorFraction * 0.5 * N * (N + 1.0)) {
    try {
      return solve_lanczos(K, m, 300);
    } catch (const ConvergenceError&) {
      // fall through to the factorization
    }
  }
  return solve_shift_invert(shifted, m, chol, delta);
}

}  // namespace mnk::manifold
