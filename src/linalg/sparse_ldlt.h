// Sparse symmetric INDEFINITE factorization A = P' L D L' P without pivoting, behind a pimpl
// (no backend type in the header). It factorizes shifted operators K - sigma M with sigma inside
// the spectrum, where SparseCholesky refuses. Backend: CHOLMOD simplicial LDL'
// (MANIKIN_SPARSE_BACKEND=CHOLMOD) or Eigen's SimplicialLDLT (EIGEN).
//
// The inertia (number of negative pivots of D) counts, by Sylvester's law of inertia, the
// eigenvalues of K x = lambda M x below sigma when A = K - sigma M with M positive definite:
// spectrum slicing uses it to index eigenvalues globally and to check that none was missed.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "linalg/sparse_cholesky.h"  // SparseMatrix

namespace mnk::linalg {

class SparseLdlt {
 public:
  SparseLdlt();
  ~SparseLdlt();
  SparseLdlt(SparseLdlt&&) noexcept;
  SparseLdlt& operator=(SparseLdlt&&) noexcept;

  // Symbolic analysis (fill-reducing ordering) of A's pattern; A is n by n, symmetric, and only
  // its upper triangle is read. Reused by every factorize() with the same pattern.
  void analyze(const SparseMatrix& A);
  // Numeric factorization; A must have the analysed pattern. SolverError on a zero or
  // non-finite pivot (A singular, or sigma on an eigenvalue to working precision).
  void factorize(const SparseMatrix& A);
  void compute(const SparseMatrix& A) {
    analyze(A);
    factorize(A);
  }
  // B := A^{-1} B for n by k B.
  void solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

  // Number of negative pivots of the last factorization (the inertia's negative count).
  Eigen::Index negative_pivots() const;
  // Smallest |pivot| / largest |pivot|: a cheap warning sign of an ill-conditioned shift.
  double pivot_ratio() const;

  Eigen::Index rows() const;
  bool analyzed() const;
  bool factorized() const;
  static const char* backend_name();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mnk::linalg
