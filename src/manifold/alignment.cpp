#include "manifold/alignment.h"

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

AlignmentSpectrum alignment_spectrum(const SparseMatrix& K, int m) {
  const int N = static_cast<int>(K.rows());
  if (m < 1 || m + 1 >= N)
    throw InvalidInputError("m = " + std::to_string(m) + " parameters need N > m + 1 samples (N = " + std::to_string(N) + ")");
  const double mean_diag = K.diagonal().sum() / N;
  if (!(mean_diag > 0.0)) throw SolverError("the alignment matrix A A^T is zero: every neighbourhood is flat in m dimensions");
  const double delta = 1e-10 * mean_diag;
  SparseMatrix shifted = K;
  for (int i = 0; i < N; ++i) shifted.coeffRef(i, i) += delta;
  linalg::SparseCholesky chol;
  chol.compute(shifted);

  // y = P (K + delta I)^{-1} P x with P the projector off the constant vector: the trivial
  // eigenpair becomes eigenvalue 0 of the operator and never competes with the wanted ones.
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
  // A start vector off the constants (ARPACK's random start would include them).
  Eigen::VectorXd start(N);
  for (int i = 0; i < N; ++i) start[i] = std::sin(1.0 + 0.7548776662466927 * i * 12.9898);
  start.array() -= start.mean();
  o.start = &start;
  const linalg::EigsResult res = linalg::eigs_shift_invert(N, -delta, op, linalg::LinearOp(), o);

  AlignmentSpectrum out;
  out.values = res.values;
  out.vectors = res.vectors;
  out.op_applications = res.op_applications;
  return out;
}

}  // namespace mnk::manifold
