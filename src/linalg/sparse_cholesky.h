// Sparse symmetric positive-definite factorization behind a pimpl, so that no backend type
// shows in a header. Backend: CHOLMOD (MANIKIN_SPARSE_BACKEND=CHOLMOD) or Eigen's simplicial
// LDLT (MANIKIN_SPARSE_BACKEND=EIGEN, no GPL code).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace mnk::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// Scratch memory for SparseCholesky::solve_in_place(B, workspace). One factorization may be
// solved against from several threads at once when each thread brings its own workspace; a
// reused workspace also saves the allocations of a solve.
class SolveWorkspace {
 public:
  SolveWorkspace();
  ~SolveWorkspace();
  SolveWorkspace(SolveWorkspace&&) noexcept;
  SolveWorkspace& operator=(SolveWorkspace&&) noexcept;

 private:
  friend class SparseCholesky;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Row-major single-precision right-hand sides, rows padded to a multiple of 4 floats so that
// every row update is whole SIMD vectors.
struct SingleRows {
  std::vector<float> values;
  Eigen::Index rows = 0, cols = 0;
  static Eigen::Index stride_for(Eigen::Index cols) { return (cols + 3) / 4 * 4; }
  Eigen::Index stride() const { return stride_for(cols); }
  // Zeroes everything when the shape changes; a same-shape resize keeps the values (the
  // padding stays zero: solves keep zero lanes zero).
  void resize(Eigen::Index n, Eigen::Index k) {
    if (n == rows && k == cols && values.size() == static_cast<std::size_t>(n * stride_for(k))) return;
    rows = n;
    cols = k;
    values.assign(static_cast<std::size_t>(n * stride_for(k)), 0.0f);
  }
  float* row(Eigen::Index j) { return values.data() + j * stride(); }
  const float* row(Eigen::Index j) const { return values.data() + j * stride(); }
};

// A factorization P A P^T = L D L^T copied out of a SparseCholesky into plain arrays, solved
// against row-major right-hand sides: one pass over L serves all k columns with contiguous
// k-wide row updates, which beats k column solves when k is around 4 to 16. Immutable, so solves
// may run from several threads at once.
class LdltRowSolver {
 public:
  LdltRowSolver() = default;
  // X = A^{-1} B in place for n by k row-major B.
  void solve_in_place(Eigen::Ref<RowMatrixXd> B) const;
  // X = A^{-1} B into X (n by k, resized; must not alias B); `scratch` is reused between calls.
  void solve(const RowMatrixXd& B, RowMatrixXd& X, RowMatrixXd& scratch) const;
  // The same in the factor's own row order: row j of B is row permutation()[j] of the system.
  // Callers that keep their vectors in that order save two permuting copies per solve.
  void solve_permuted_in_place(Eigen::Ref<RowMatrixXd> B) const;
  // X = A^{-1} B in the factor's order, into X (resized; must not alias B): no copy of B.
  void solve_permuted(const RowMatrixXd& B, RowMatrixXd& X) const;
  // The same in single precision (a float copy of L and D, float sweeps): X = A^{-1} B to about
  // 1e-6 relative, at roughly half the memory traffic. Meant for preconditioners, where that
  // accuracy is plenty; `scratch` is reused between calls.
  void solve_permuted_single(const RowMatrixXd& B, RowMatrixXd& X, SingleRows& scratch) const;
  // In place on single-precision rows (B.cols columns, B.stride() floats per row). Returns
  // sum over columns of b^T A^-1 b, which the diagonal pass gets for free as
  // sum_j |(L^-1 b)_j|^2 / d_j: a preconditioned CG's <r, z> without a pass over r and z.
  double solve_permuted_single_in_place(SingleRows& B) const;
  const std::vector<int>& permutation() const { return perm_; }
  Eigen::Index rows() const { return n_; }

 private:
  friend class SparseCholesky;
  void build_rows();
  void sweep(double* y, const double* src, Eigen::Index k) const;  // fills the by-row copy from the by-column one

  Eigen::Index n_ = 0;
  std::vector<int> perm_;  // row j of the permuted system is row perm_[j] of A
  // Strictly lower part of the unit L by column (for L^T x = z) and by row (for L z = y), so
  // that both sweeps gather into registers instead of scattering.
  std::vector<int> colptr_, rowind_, rowptr_, colind_;
  std::vector<double> values_, rvalues_;
  Eigen::VectorXd d_;
  std::vector<float> values_single_, rvalues_single_, dinv_single_;  // for solve_permuted_single
};

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  // Symbolic analysis (fill-reducing ordering) of A's pattern; A is n by n, symmetric, and
  // only its upper triangle is read. Reused by every factorize() with the same pattern.
  void analyze(const SparseMatrix& A);
  // Numeric factorization; A must have the analysed pattern. SolverError when A is not
  // positive definite.
  void factorize(const SparseMatrix& A);
  void compute(const SparseMatrix& A) {
    analyze(A);
    factorize(A);
  }
  // X = A^{-1} B for n by k B.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const;
  // The same, thread-safe for distinct workspaces (the plain forms share one scratch area
  // inside this object and must not run concurrently).
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> B, SolveWorkspace& workspace) const;

  // The current numeric factor as an LdltRowSolver (a copy; this object is unchanged).
  LdltRowSolver row_solver() const;

  Eigen::Index rows() const;
  bool factorized() const;
  // Nonzeros of the Cholesky factor predicted by analyze(); -1 if the backend does not say.
  double analyzed_factor_nonzeros() const;
  static const char* backend_name();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mnk::linalg
