#include "reparam/local_rbf.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace mnk::reparam {

Eigen::MatrixXd rbf_matrix(const Eigen::MatrixXd& R, RbfKernel kernel, double sigma) {
  // R is symmetric with a zero diagonal: evaluate the kernel once per pair.
  const Eigen::Index k = R.rows();
  Eigen::MatrixXd Phi(k, k);
  const double diag = rbf_value(kernel, 0.0, sigma);
  for (Eigen::Index b = 0; b < k; ++b) {
    Phi(b, b) = diag;
    for (Eigen::Index a = b + 1; a < k; ++a) Phi(a, b) = Phi(b, a) = rbf_value(kernel, R(a, b), sigma);
  }
  return Phi;
}

Eigen::MatrixXd pairwise_distances(const Eigen::Ref<const RowMatrix>& C) {
  const Eigen::Index k = C.rows();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index b = a + 1; b < k; ++b) R(a, b) = R(b, a) = (C.row(a) - C.row(b)).norm();
  return R;
}

LocalRbfSolution solve_local_rbf(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& F) {
  LocalRbfSolution out;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Phi);
  const Eigen::MatrixXd inv = lu.inverse();
  const double norm1 = Phi.cwiseAbs().colwise().sum().maxCoeff();
  const double inv_norm1 = inv.cwiseAbs().colwise().sum().maxCoeff();
  out.condition = norm1 * inv_norm1;
  if (!std::isfinite(out.condition)) out.condition = std::numeric_limits<double>::infinity();
  out.W = inv * F;
  out.loo_errors = out.W.array().colwise() / inv.diagonal().array();
  out.loocv = out.loo_errors.squaredNorm();
  if (!std::isfinite(out.loocv)) out.loocv = std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace mnk::reparam
