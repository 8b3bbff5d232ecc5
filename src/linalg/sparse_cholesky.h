// Sparse symmetric positive-definite factorization behind a pimpl, so that no backend type
// shows in a header. Backend: CHOLMOD (MANIKIN_SPARSE_BACKEND=CHOLMOD) or Eigen's simplicial
// LDLT (MANIKIN_SPARSE_BACKEND=EIGEN, no GPL code).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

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

  Eigen::Index rows() const;
  bool factorized() const;
  static const char* backend_name();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mnk::linalg
