// One local RBF system of eq. 7.4/7.5: Phi W = F over the k samples of a local space, with
// F = [s_N(j) - s_i] (the constant term is the local space's own parameter s_i), its condition
// number, and the leave-one-out errors by Rippa's formula (eq. 7.7).
#pragma once

#include "manifold/dense_types.h"
#include "reparam/rbf_kernel.h"

namespace mnk::reparam {

// R  k by k pairwise distances of the centres (symmetric, zero diagonal) -> Phi_ab = Phi(R_ab).
Eigen::MatrixXd rbf_matrix(const Eigen::MatrixXd& R, RbfKernel kernel, double sigma);

// k by k Euclidean distances between the rows of C.
Eigen::MatrixXd pairwise_distances(const Eigen::Ref<const RowMatrix>& C);

struct LocalRbfSolution {
  Eigen::MatrixXd W;           // k by m weights (rows follow the centres)
  Eigen::MatrixXd loo_errors;  // k by m: e_l = W_l / (Phi^{-1})_ll = s_l - psi^(l)(u_l) (eq. 7.7)
  double loocv = 0.0;          // sum_l |e_l|^2 (eq. 7.6)
  double condition = 0.0;      // 1-norm condition number |Phi|_1 |Phi^{-1}|_1; +inf if singular
};

// Solves Phi W = F by LU with partial pivoting and the explicit inverse, which Rippa's formula
// needs anyway (k is small, so the inverse costs about as much as the solve). The solution is
// returned even when ill-conditioned: the caller compares `condition` with its limit.
LocalRbfSolution solve_local_rbf(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& F);

}  // namespace mnk::reparam
