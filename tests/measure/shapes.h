// Test shapes for the tape: elliptic cylinders (optionally capped, with irregular vertex
// spacing), prisms over any closed outline, and a helper to put landmarks on vertices.
#pragma once

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "measure/landmarks.h"
#include "mesh/tri_mesh.h"

namespace mnk::test {

// A prism along +Y over the closed outline outline(t), t in [0, 1), n_around x n_rows quads,
// every other row turned by half a step unless !stagger (so slices cross slanted edges, as on
// a body), angles
// jittered by up to `jitter` steps (deterministic seed). caps: close both ends with fans.
inline TriMesh prism(const std::function<Eigen::Vector2d(double)>& outline, int n_around, int n_rows,
                     double height, bool caps, double jitter = 0.0, bool stagger = true) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  TriMesh m;
  const int nv = n_around * (n_rows + 1) + (caps ? 2 : 0);
  m.V.resize(nv, 3);
  for (int r = 0; r <= n_rows; ++r)
    for (int i = 0; i < n_around; ++i) {
      const double t = (i + (stagger ? 0.5 * (r % 2) : 0.0) + u(rng)) / n_around;
      const Eigen::Vector2d p = outline(t - std::floor(t));
      m.V.row(r * n_around + i) << p.x(), height * r / n_rows, p.y();
    }
  std::vector<Eigen::Vector3i> f;
  for (int r = 0; r < n_rows; ++r)
    for (int i = 0; i < n_around; ++i) {
      const int a = r * n_around + i, b = r * n_around + (i + 1) % n_around;
      const int c = (r + 1) * n_around + (i + 1) % n_around, d = (r + 1) * n_around + i;
      // Outward for an outline running from +x towards +z (as (cos, sin) does).
      f.push_back({a, d, c});
      f.push_back({a, c, b});
    }
  if (caps) {
    const int bottom = nv - 2, top = nv - 1;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int i = 0; i < n_around; ++i) c += Eigen::Vector2d(m.V(i, 0), m.V(i, 2));
    c /= n_around;
    m.V.row(bottom) << c.x(), 0, c.y();
    m.V.row(top) << c.x(), height, c.y();
    for (int i = 0; i < n_around; ++i) {
      const int j = (i + 1) % n_around;
      f.push_back({bottom, i, j});
      f.push_back({top, n_rows * n_around + j, n_rows * n_around + i});
    }
  }
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t k = 0; k < f.size(); ++k) m.F.row(k) = f[k].transpose();
  return m;
}

inline TriMesh elliptic_cylinder(double a, double b, int n_around, int n_rows, double height, bool caps,
                                 double jitter = 0.0) {
  return prism([=](double t) { return Eigen::Vector2d(a * std::cos(2 * M_PI * t), b * std::sin(2 * M_PI * t)); },
               n_around, n_rows, height, caps, jitter);
}

// A landmark on the vertex of `m` nearest p.
inline measure::Landmark landmark_near(const TriMesh& m, const std::string& id, const Eigen::Vector3d& p) {
  Eigen::Index v;
  (m.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&v);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == v) {
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        b[k] = 1;
        return measure::surface_landmark(id, m.F, static_cast<int32_t>(f), b, "test");
      }
  return {};
}

}  // namespace mnk::test
