// The global alignment of Algorithm 6.1: the sparse matrices L and M of eq. 6.16, A = L M, and
// the eigenvectors of A A^T (eq. 6.15) for its 2nd to (m+1)-th smallest eigenvalues.
#pragma once

#include <vector>

#include "linalg/sparse_cholesky.h"
#include "manifold/local_space.h"

namespace mnk::manifold {

// L  N by kN: block i is L_i (I - r e^T), where L_i selects the neighbours of i (L_i(N_i(j), j)
// = 1). With r = e_1 this is eq. 6.16's [L_1 ... L_N] - I_N (x) e_k^T, so that S L = [S_1 ... S_N]
// holds the neighbourhoods' parameters offset by their reference points.
linalg::SparseMatrix alignment_L(const IndexMatrix& neighbors, const Eigen::VectorXd& r);

// M  kN by kN block diagonal, block i = I_k - T_i^+ T_i.
linalg::SparseMatrix alignment_M(const std::vector<LocalSpace>& spaces);

// How the m smallest nontrivial eigenpairs of A A^T are found.
//  ShiftInvert: Lanczos on (K + delta I)^{-1}, few iterations, one sparse Cholesky factorization;
//    best when the factor stays sparse (low intrinsic dimension, the Swiss roll).
//  Lanczos: Lanczos on K itself, many cheap iterations, no factorization; best when the factor
//    fills in (high-dimensional shape spaces: k = 30, m = 10 fills it almost completely).
//  Auto: ShiftInvert unless the analysed factor is more than kDenseFactorFraction dense, then
//    Lanczos, falling back to ShiftInvert if Lanczos does not converge within its budget.
// Dense: a full symmetric eigendecomposition, which Auto uses for small N (<= kDenseLimit),
// where ARPACK's Lanczos basis would be nearly as large as the problem.
enum class Eigensolver { Auto = 0, ShiftInvert = 1, Lanczos = 2, Dense = 3 };
constexpr double kDenseFactorFraction = 0.2;
constexpr int kDenseLimit = 400;

struct AlignmentSpectrum {
  Eigen::VectorXd values;  // the m eigenvalues lambda_2 .. lambda_{m+1} of A A^T, ascending
  Eigen::MatrixXd vectors; // N by m unit eigenvectors, each orthogonal to the constant vector
  int op_applications = 0;
  Eigensolver used = Eigensolver::ShiftInvert;
};

// The m smallest eigenpairs of K = A A^T after the trivial one (the constant vector, eigenvalue
// 0), by ARPACK restricted to the complement of the constants. Shift-invert uses
// (K + delta I)^{-1}, delta a tiny multiple of K's mean diagonal (the "1/lambda" form of
// section 6.3).
AlignmentSpectrum alignment_spectrum(const linalg::SparseMatrix& K, int m, Eigensolver solver = Eigensolver::Auto);

}  // namespace mnk::manifold
