#include "manifold/local_space.h"

#include <Eigen/Eigenvalues>
#include <string>

#include "core/error.h"

namespace mnk::manifold {

Eigen::VectorXd reference_weights(Centering c, int k) {
  if (c == Centering::Mean) return Eigen::VectorXd::Constant(k, 1.0 / k);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(k);
  r[0] = 1.0;
  return r;
}

LocalEigen local_gram_eigen(const Eigen::Ref<const RowMatrix>& Xn, const Eigen::VectorXd& r, int which) {
  const Eigen::RowVectorXd ref = r.transpose() * Xn;
  const RowMatrix D = Xn.rowwise() - ref;  // its rows are the columns of X_i
  const Eigen::MatrixXd G = D * D.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);
  if (eig.info() != Eigen::Success)
    throw SolverError("eigen-decomposition of the Gram matrix of neighbourhood " + std::to_string(which) + " failed");
  LocalEigen out;
  out.values = eig.eigenvalues().reverse().cwiseMax(0.0);
  out.vectors = eig.eigenvectors().rowwise().reverse();
  return out;
}

LocalSpace local_space(const LocalEigen& eig, int m, int which) {
  const double top = eig.values[0];
  if (!(top > 0.0) || eig.values[m - 1] <= kRankTolerance * top)
    throw SolverError("neighbourhood " + std::to_string(which) + " spans fewer than m = " + std::to_string(m) +
                      " directions (eigenvalue ratio lambda_m / lambda_1 = " +
                      std::to_string(top > 0 ? eig.values[m - 1] / top : 0.0) + "); lower m or raise k");
  const Eigen::VectorXd sigma = eig.values.head(m).cwiseSqrt();
  const auto V = eig.vectors.leftCols(m);
  LocalSpace out;
  out.T = sigma.asDiagonal() * V.transpose();
  out.T_pinv = V * sigma.cwiseInverse().asDiagonal();
  return out;
}

}  // namespace mnk::manifold
