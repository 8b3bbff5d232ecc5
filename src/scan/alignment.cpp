#include "scan/alignment.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "scan/point_tree.h"

namespace mnk::scan {

MatrixX3d Rigid::apply(const MatrixX3d& X) const {
  MatrixX3d Y = X * R.transpose();
  Y.rowwise() += t.transpose();
  return Y;
}

Rigid Rigid::inverse() const {
  Rigid r;
  r.R = R.transpose();
  r.t = -(r.R * t);
  return r;
}

Rigid Rigid::then(const Rigid& next) const {
  Rigid r;
  r.R = next.R * R;
  r.t = next.R * t + next.t;
  return r;
}

Rigid fit_rigid(const MatrixX3d& A, const MatrixX3d& B, double* scale) {
  if (A.rows() != B.rows() || A.rows() < 3) throw InvalidInputError("a rigid fit needs at least 3 point pairs");
  const Eigen::RowVector3d ca = A.colwise().mean(), cb = B.colwise().mean();
  const MatrixX3d a = A.rowwise() - ca, b = B.rowwise() - cb;
  const Eigen::Matrix3d S = b.transpose() * a / static_cast<double>(A.rows());
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sv = svd.singularValues();
  if (sv[1] <= 1e-9 * std::max(1.0, sv[0])) throw InvalidInputError("the landmark points are collinear");
  Eigen::Vector3d d(1, 1, 1);
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) d[2] = -1;
  Rigid r;
  r.R = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  double s = 1;
  if (scale) {
    const double var = a.squaredNorm() / static_cast<double>(A.rows());
    s = var > 0 ? sv.dot(d) / var : 1;
    *scale = s;
  }
  r.t = cb.transpose() - s * r.R * ca.transpose();
  return r;
}

Rigid icp_rigid(const MatrixX3d& points, const MatrixX3d& target, const Rigid& start, int iterations, double keep,
                double* mean_distance) {
  const PointTree tree(target);
  Rigid T = start;
  const Eigen::Index n = points.rows();
  std::vector<std::pair<double, Eigen::Index>> pairs(static_cast<std::size_t>(n));
  std::vector<int> match(static_cast<std::size_t>(n));
  double mean = 0, previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= iterations; ++it) {
    for (Eigen::Index i = 0; i < n; ++i) {
      double d2 = 0;
      match[static_cast<std::size_t>(i)] = tree.nearest(T.apply(Eigen::Vector3d(points.row(i).transpose())), &d2);
      pairs[static_cast<std::size_t>(i)] = {d2, i};
    }
    const auto m = static_cast<std::size_t>(std::max<double>(3.0, keep * static_cast<double>(n)));
    std::nth_element(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(m - 1), pairs.end());
    mean = 0;
    for (std::size_t a = 0; a < m; ++a) mean += std::sqrt(pairs[a].first);
    mean /= static_cast<double>(m);
    // Converged: the trimmed mean no longer falls by a thousandth.
    if (it == iterations || mean > previous * (1 - 1e-3)) break;
    previous = mean;
    MatrixX3d A(static_cast<Eigen::Index>(m), 3), B(static_cast<Eigen::Index>(m), 3);
    for (std::size_t a = 0; a < m; ++a) {
      const Eigen::Index i = pairs[a].second;
      A.row(static_cast<Eigen::Index>(a)) = points.row(i);
      B.row(static_cast<Eigen::Index>(a)) = target.row(match[static_cast<std::size_t>(i)]);
    }
    T = fit_rigid(A, B);
  }
  if (mean_distance) *mean_distance = mean;
  return T;
}

namespace {

// Every k-th row, so that candidate searches look at about `target` points.
MatrixX3d subsample(const MatrixX3d& P, Eigen::Index target) {
  const Eigen::Index step = std::max<Eigen::Index>(1, P.rows() / target);
  MatrixX3d S((P.rows() + step - 1) / step, 3);
  for (Eigen::Index i = 0, r = 0; i < P.rows(); i += step, ++r) S.row(r) = P.row(i);
  return S;
}

// A rotation taking unit vector u to +Y.
Eigen::Matrix3d rotation_to_up(const Eigen::Vector3d& u) {
  return Eigen::Quaterniond::FromTwoVectors(u, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

double height_along(const MatrixX3d& P, const Eigen::Vector3d& axis) {
  const Eigen::VectorXd h = P * axis;
  return h.maxCoeff() - h.minCoeff();
}

}  // namespace

MatrixX3d scaled_about_floor(const MatrixX3d& V, double s) {
  const Eigen::RowVector3d c = V.colwise().mean();
  const double floor = V.col(1).minCoeff();
  MatrixX3d W = V;
  for (Eigen::Index i = 0; i < W.rows(); ++i) {
    W(i, 0) = c[0] + s * (W(i, 0) - c[0]);
    W(i, 1) = floor + s * (W(i, 1) - floor);
    W(i, 2) = c[2] + s * (W(i, 2) - c[2]);
  }
  return W;
}

Rigid auto_align(const MatrixX3d& scan_points, const MatrixX3d& template_V, double* template_scale) {
  const MatrixX3d S = subsample(scan_points, 1500);
  const Eigen::Vector3d c = scan_points.colwise().mean().transpose();
  const MatrixX3d Q = scan_points.rowwise() - c.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Q.transpose() * Q);
  const Eigen::Vector3d axis = es.eigenvectors().col(2);
  const double scan_height = height_along(scan_points, axis);
  const double template_height = height_along(template_V, Eigen::Vector3d::UnitY());
  const double s = scan_height / template_height;
  const MatrixX3d Tv = scaled_about_floor(template_V, s);
  const Eigen::Vector3d tcs = Tv.colwise().mean().transpose();
  const MatrixX3d Tsub = subsample(Tv, 1500);
  double best = std::numeric_limits<double>::infinity();
  Rigid best_T;
  for (int sign : {1, -1}) {
    const Eigen::Matrix3d up = rotation_to_up(sign * axis);
    for (int h = 0; h < 12; ++h) {
      Rigid T;
      T.R = Eigen::AngleAxisd(h * M_PI / 6.0, Eigen::Vector3d::UnitY()).toRotationMatrix() * up;
      T.t = tcs - T.R * c;
      double fwd = 0;
      T = icp_rigid(S, Tv, T, 6, 0.8, &fwd);
      // Symmetric: the template's points onto the moved scan too, so that a back-to-front
      // candidate that covers the template with only part of the scan loses.
      const PointTree moved(T.apply(S));
      std::vector<double> d(static_cast<std::size_t>(Tsub.rows()));
      for (Eigen::Index i = 0; i < Tsub.rows(); ++i) {
        double d2 = 0;
        moved.nearest(Tsub.row(i).transpose(), &d2);
        d[static_cast<std::size_t>(i)] = std::sqrt(d2);
      }
      const auto m = d.size() * 8 / 10;
      std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(m), d.end());
      const double back = std::accumulate(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(m), 0.0) / static_cast<double>(m);
      if (fwd + back < best) {
        best = fwd + back;
        best_T = T;
      }
    }
  }
  double mean = 0;
  best_T = icp_rigid(S, Tv, best_T, 100, 0.9, &mean);
  if (template_scale) *template_scale = s;
  return best_T;
}

}  // namespace mnk::scan
