// Affine least-squares maps y = intercept + B^T x, fitted column-pivoted QR (ordinary least
// squares) or, with standardised inputs, ridge regression.
#pragma once

#include <Eigen/Core>

namespace mnk::eval {

struct AffineMap {
  Eigen::VectorXd intercept;  // m
  Eigen::MatrixXd B;          // p x m
  Eigen::VectorXd apply(const Eigen::VectorXd& x) const { return intercept + B.transpose() * x; }
};

// Ordinary least squares of Y (n x m) on [1 X] (X n x p) by column-pivoted Householder QR.
// InvalidInputError when the sizes disagree or n < p + 1.
AffineMap fit_ols(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y);

// Ridge regression: inputs standardised by their sample mean and deviation (a constant column
// is dropped), minimises |Y - 1 b^T - Z W|^2 + lambda |W|^2 with the intercept unpenalised;
// returned in the units of X. InvalidInputError on size mismatch, n < 2 or lambda < 0.
AffineMap fit_ridge(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, double lambda);

}  // namespace mnk::eval
