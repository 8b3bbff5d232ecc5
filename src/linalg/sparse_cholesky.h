// Sparse symmetric positive-definite factorization behind a pimpl, so that no backend type
// shows in a header. Backend: CHOLMOD (MANIKIN_SPARSE_BACKEND=CHOLMOD) or Eigen's simplicial
// LDLT (MANIKIN_SPARSE_BACKEND=EIGEN, no GPL code).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace mnk::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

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
