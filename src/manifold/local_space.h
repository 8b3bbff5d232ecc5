// One local tangent space of Algorithm 6.1: the k x k Gram matrix of a neighbourhood (the
// trick of section 6.3, so that nothing n x n is ever formed), its top-m eigenpairs, the local
// coordinates T_i = Sigma_i V_i^T and the pseudo-inverse T_i^+.
#pragma once

#include "manifold/dense_types.h"

namespace mnk::manifold {

// Which point a neighbourhood is offset by. Sample: X_i = [x_N(1) ... x_N(k)] - x_i e^T, the
// thesis' choice (reconstruction is exact at the samples). Mean: the neighbourhood mean, as in
// LTSA (Zhang and Zha 2002); kept for comparison.
enum class Centering { Sample = 0, Mean = 1 };

// r in R^k with reference point x_ref = sum_j r_j x_N(j): e_1 (the sample itself comes first
// in its neighbour list) or e / k.
Eigen::VectorXd reference_weights(Centering c, int k);

// Eigenpairs of the k x k Gram matrix X_i^T X_i (its eigenvalues are the squared singular values
// of X_i, its eigenvectors the right singular vectors).
struct LocalEigen {
  Eigen::VectorXd values;   // k eigenvalues, descending, clamped at 0
  Eigen::MatrixXd vectors;  // k by k, column j belongs to values[j]
};

struct LocalSpace {
  Eigen::MatrixXd T;       // m by k local coordinates Sigma_i V_i^T
  Eigen::MatrixXd T_pinv;  // k by m, V_i Sigma_i^{-1}
};

// Xn  k by n rows x_N(1) ... x_N(k) of one neighbourhood; r its reference weights.
// `which` names the neighbourhood in error messages.
LocalEigen local_gram_eigen(const Eigen::Ref<const RowMatrix>& Xn, const Eigen::VectorXd& r, int which);

// The rank-m local coordinates, 1 <= m < k. SolverError when the neighbourhood spans fewer than
// m directions (eigenvalue ratio below kRankTolerance), so T_i has no rank-m pseudo-inverse.
LocalSpace local_space(const LocalEigen& eig, int m, int which);

// Eigenvalue ratio lambda_m / lambda_1 below which a neighbourhood counts as rank deficient:
// singular values 1e-6 apart, about as far as a Gram matrix resolves them in double precision.
constexpr double kRankTolerance = 1e-12;

}  // namespace mnk::manifold
