#include "eval/linear_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::eval {
namespace {

void check_sizes(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, Eigen::Index min_rows) {
  if (X.rows() != Y.rows())
    throw InvalidInputError("regression inputs have " + std::to_string(X.rows()) + " rows, outputs " +
                            std::to_string(Y.rows()));
  if (X.rows() < min_rows)
    throw InvalidInputError("regression needs at least " + std::to_string(min_rows) + " samples, has " +
                            std::to_string(X.rows()));
}

}  // namespace

AffineMap fit_ols(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  check_sizes(X, Y, X.cols() + 1);
  Eigen::MatrixXd A(X.rows(), X.cols() + 1);
  A.col(0).setOnes();
  A.rightCols(X.cols()) = X;
  const Eigen::MatrixXd beta = A.colPivHouseholderQr().solve(Y);
  return {beta.row(0).transpose(), beta.bottomRows(X.cols())};
}

AffineMap fit_ridge(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, double lambda) {
  check_sizes(X, Y, 2);
  if (!(lambda >= 0)) throw InvalidInputError("ridge lambda must be >= 0, is " + std::to_string(lambda));
  const double n = static_cast<double>(X.rows());
  const Eigen::RowVectorXd mx = X.colwise().mean(), my = Y.colwise().mean();
  Eigen::MatrixXd Z = X.rowwise() - mx;
  Eigen::VectorXd scale(X.cols());  // 1 / deviation; 0 drops a constant column
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    const double sd = std::sqrt(Z.col(j).squaredNorm() / n);
    scale[j] = sd > 1e-12 * (1.0 + std::abs(mx[j])) ? 1.0 / sd : 0.0;
    Z.col(j) *= scale[j];
  }
  Eigen::MatrixXd G = Z.transpose() * Z;
  G.diagonal().array() += lambda;
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    if (scale[j] == 0) G(j, j) = 1;  // a dropped column: its row of Z^T Y is zero, so W row = 0
  const Eigen::MatrixXd W = G.ldlt().solve(Z.transpose() * (Y.rowwise() - my));
  AffineMap m;
  m.B = scale.asDiagonal() * W;
  m.intercept = my.transpose() - m.B.transpose() * mx.transpose();
  return m;
}

}  // namespace mnk::eval
