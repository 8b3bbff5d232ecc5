// How well recovered parameters match known coordinates: the best affine map from parameters
// to truth (least squares), its R^2 per axis, and Spearman's rank correlation per axis.
#pragma once

#include <Eigen/QR>
#include <algorithm>
#include <numeric>
#include <vector>

#include "manifold/dense_types.h"

namespace mnk::test {

struct AffineFit {
  Eigen::MatrixXd B;          // (m + 1) by d: truth ~ [S 1] B
  RowMatrix predicted;        // N by d
  Eigen::VectorXd r_squared;  // per truth axis
  Eigen::VectorXd spearman;   // per truth axis, predicted vs truth
};

inline Eigen::VectorXd ranks(const Eigen::VectorXd& v) {
  std::vector<int> order(static_cast<std::size_t>(v.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return v[a] < v[b]; });
  Eigen::VectorXd r(v.size());
  for (std::size_t a = 0; a < order.size(); ++a) r[order[a]] = static_cast<double>(a);
  return r;
}

inline double pearson(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::ArrayXd x = a.array() - a.mean(), y = b.array() - b.mean();
  return (x * y).sum() / std::sqrt((x * x).sum() * (y * y).sum());
}

inline AffineFit affine_fit(const RowMatrix& S, const RowMatrix& truth) {
  Eigen::MatrixXd A(S.rows(), S.cols() + 1);
  A << S, Eigen::VectorXd::Ones(S.rows());
  AffineFit f;
  f.B = A.colPivHouseholderQr().solve(Eigen::MatrixXd(truth));
  f.predicted = A * f.B;
  f.r_squared.resize(truth.cols());
  f.spearman.resize(truth.cols());
  for (Eigen::Index c = 0; c < truth.cols(); ++c) {
    const Eigen::VectorXd t = truth.col(c), p = f.predicted.col(c);
    f.r_squared[c] = 1.0 - (t - p).squaredNorm() / (t.array() - t.mean()).square().sum();
    f.spearman[c] = pearson(ranks(p), ranks(t));
  }
  return f;
}

}  // namespace mnk::test
