#include "scan/scan_cloud.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "core/error.h"
#include "scan/point_tree.h"

namespace mnk::scan {

const char* units_name(Units u) { return u == Units::Metres ? "m" : "mm"; }

Units detect_units(const MatrixX3d& P) {
  if (P.rows() < 3) throw InvalidInputError("a scan needs at least 3 points to detect its units");
  const Eigen::RowVector3d c = P.colwise().mean();
  const MatrixX3d Q = P.rowwise() - c;
  const Eigen::Matrix3d C = Q.transpose() * Q;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const Eigen::Vector3d axis = es.eigenvectors().col(2);
  const Eigen::VectorXd h = Q * axis;
  const double extent = h.maxCoeff() - h.minCoeff();
  if (extent >= 0.3 && extent <= 3.0) return Units::Metres;
  if (extent >= 300.0 && extent <= 3000.0) return Units::Millimetres;
  char msg[240];
  std::snprintf(msg, sizeof msg,
                "the scan is %.4g file units along its longest axis: neither a standing human in metres "
                "(0.3 to 3) nor in millimetres (300 to 3000); convert it to mm or m",
                extent);
  throw RangeError(msg);
}

MatrixX3d vertex_normals(const MatrixX3d& V, const MatrixX3i& F) {
  MatrixX3d N = MatrixX3d::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();  // |n| = 2 area
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += n;
  }
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    const double l = N.row(i).norm();
    if (l > 0) N.row(i) /= l;
  }
  return N;
}

namespace {

// Normals of points from the principal axes of their 12 nearest neighbours.
// Also returns the median nearest-neighbour distance.
double neighbour_normals(const MatrixX3d& P, const std::vector<uint8_t>& need, MatrixX3d& N) {
  const PointTree tree(P);
  int idx[12];
  double d2[12];
  std::vector<double> nn;
  nn.reserve(static_cast<std::size_t>(P.rows()));
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const int n = tree.nearest(P.row(i).transpose(), need[static_cast<std::size_t>(i)] ? 12 : 2, idx, d2);
    if (n > 1) nn.push_back(std::sqrt(d2[1]));
    if (!need[static_cast<std::size_t>(i)]) continue;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int a = 0; a < n; ++a) m += P.row(idx[a]).transpose();
    m /= n;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (int a = 0; a < n; ++a) {
      const Eigen::Vector3d d = P.row(idx[a]).transpose() - m;
      C += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    N.row(i) = es.eigenvectors().col(0).transpose();
  }
  if (nn.empty()) return 0;
  std::nth_element(nn.begin(), nn.begin() + static_cast<std::ptrdiff_t>(nn.size() / 2), nn.end());
  return nn[nn.size() / 2];
}

}  // namespace

ScanCloud make_scan_cloud(const TriMesh& scan, const Units* units) {
  if (scan.V.rows() < 100)
    throw InvalidInputError("the scan has " + std::to_string(scan.V.rows()) + " points; a body scan needs at least 100");
  if (!scan.V.allFinite()) throw InvalidInputError("the scan has a non-finite coordinate");
  ScanCloud c;
  c.units = units ? *units : detect_units(scan.V);
  c.P = scan.V * (c.units == Units::Metres ? 1000.0 : 1.0);
  c.had_faces = scan.F.rows() > 0;
  c.boundary.assign(static_cast<std::size_t>(c.P.rows()), 0);
  std::vector<uint8_t> need(static_cast<std::size_t>(c.P.rows()), 1);
  if (c.had_faces) {
    c.N = vertex_normals(c.P, scan.F);
    for (Eigen::Index i = 0; i < c.N.rows(); ++i) need[static_cast<std::size_t>(i)] = c.N.row(i).squaredNorm() == 0;
    // Boundary edges: used by one face (either orientation counted together).
    std::map<std::pair<int32_t, int32_t>, int> uses;
    for (Eigen::Index f = 0; f < scan.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        int32_t a = scan.F(f, k), b = scan.F(f, (k + 1) % 3);
        if (a > b) std::swap(a, b);
        ++uses[{a, b}];
      }
    for (const auto& [e, n] : uses)
      if (n == 1) c.boundary[static_cast<std::size_t>(e.first)] = c.boundary[static_cast<std::size_t>(e.second)] = 1;
  } else {
    c.N = MatrixX3d::Zero(c.P.rows(), 3);
  }
  c.spacing = neighbour_normals(c.P, need, c.N);
  return c;
}

void orient_normals(ScanCloud& cloud, const MatrixX3d& V, const MatrixX3d& VN) {
  const PointTree tree(V);
  for (Eigen::Index i = 0; i < cloud.P.rows(); ++i) {
    const int v = tree.nearest(cloud.P.row(i).transpose());
    if (cloud.N.row(i).dot(VN.row(v)) < 0) cloud.N.row(i) *= -1.0;
  }
}

}  // namespace mnk::scan
