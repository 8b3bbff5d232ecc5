#include "spectrum/spectrum_fixtures.h"

#include <cmath>
#include <vector>

#include "io/mesh_io.h"
#include "io/target_format.h"
#include "support/test_data.h"

namespace mnk::test {

TriMesh uv_sphere(int n_lat, int n_lon, double radius) {
  TriMesh m;
  const int n = n_lat * n_lon + 2;
  m.V.resize(n, 3);
  for (int i = 0; i < n_lat; ++i) {
    const double theta = M_PI * (i + 1) / (n_lat + 1);
    for (int j = 0; j < n_lon; ++j) {
      const double phi = 2 * M_PI * j / n_lon;
      m.V.row(i * n_lon + j) << radius * std::sin(theta) * std::cos(phi),
          radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta);
    }
  }
  const int north = n - 2, south = n - 1;
  m.V.row(north) << 0, 0, radius;
  m.V.row(south) << 0, 0, -radius;
  std::vector<Eigen::Vector3i> f;
  for (int j = 0; j < n_lon; ++j) {
    const int j1 = (j + 1) % n_lon;
    f.emplace_back(north, j, j1);
    f.emplace_back(south, (n_lat - 1) * n_lon + j1, (n_lat - 1) * n_lon + j);
    for (int i = 0; i + 1 < n_lat; ++i) {
      const int a = i * n_lon + j, b = (i + 1) * n_lon + j, c = (i + 1) * n_lon + j1, d = i * n_lon + j1;
      f.emplace_back(a, b, c);
      f.emplace_back(a, c, d);
    }
  }
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) m.F.row(i) = f[i].transpose();
  return m;
}

namespace {

// A closed planar curve of perimeter 2 pi radius, sampled at n points of equal arc length:
// the circle when bend = 0, else r(t) = 1 + bend cos 2t (an oval pinched at t = pi/2), rescaled.
std::vector<Eigen::Vector2d> cross_section(int n, double radius, double bend) {
  const int fine = 4096 * 4;
  std::vector<Eigen::Vector2d> p(fine + 1);
  std::vector<double> s(fine + 1, 0.0);
  for (int i = 0; i <= fine; ++i) {
    const double t = 2 * M_PI * i / fine;
    const double rr = 1.0 + bend * std::cos(2 * t) - 0.5 * bend * std::cos(t) * std::cos(t) * std::cos(t);
    p[i] = Eigen::Vector2d(rr * std::cos(t), rr * std::sin(t));
    if (i > 0) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  }
  const double scale = 2 * M_PI * radius / s[fine];
  std::vector<Eigen::Vector2d> out(n);
  int seg = 0;
  for (int k = 0; k < n; ++k) {
    const double target = s[fine] * k / n;
    while (s[seg + 1] < target) ++seg;
    const double a = (target - s[seg]) / (s[seg + 1] - s[seg]);
    out[k] = scale * ((1 - a) * p[seg] + a * p[seg + 1]);
  }
  return out;
}

}  // namespace

TriMesh tube(int n_around, int n_along, double radius, double length, double bend) {
  const auto ring = cross_section(n_around, radius, bend);
  TriMesh m;
  m.V.resize(n_around * (n_along + 1), 3);
  for (int i = 0; i <= n_along; ++i)
    for (int j = 0; j < n_around; ++j)
      m.V.row(i * n_around + j) << ring[j].x(), ring[j].y(), length * i / n_along;
  m.F.resize(2 * n_around * n_along, 3);
  int k = 0;
  for (int i = 0; i < n_along; ++i)
    for (int j = 0; j < n_around; ++j) {
      const int j1 = (j + 1) % n_around;
      const int a = i * n_around + j, b = i * n_around + j1, c = (i + 1) * n_around + j1, d = (i + 1) * n_around + j;
      m.F.row(k++) << a, b, c;
      m.F.row(k++) << a, c, d;
    }
  return m;
}

TriMesh makehuman_body_with(const std::vector<std::pair<std::string, double>>& targets) {
  TriMesh full = io::read_mesh(makehuman_base_obj());
  const std::string dir = shared_dir() + "/data/makehuman-hm08/targets/";
  for (const auto& [name, weight] : targets) {
    const io::MorphTarget t = io::read_target(dir + name, full.V.rows());
    for (std::size_t k = 0; k < t.index.size(); ++k) full.V.row(t.index[k]) += weight * t.delta.row(k);
  }
  return extract_label(full, "body");
}

std::vector<TriMesh> makehuman_sample_bodies(int count) {
  std::vector<TriMesh> bodies;
  for (int i = 0; i < count; ++i) {
    const double a = 0.5 + 0.5 * std::sin(1.3 * i), b = 0.5 + 0.5 * std::cos(0.7 * i + 1.0);
    const double c = std::fmod(0.37 * i, 1.0);
    bodies.push_back(makehuman_body_with(
        {{"macrodetails/universal-female-young-averagemuscle-averageweight.target", a},
         {"macrodetails/universal-male-young-maxmuscle-maxweight.target", b},
         {"torso/torso-scale-horiz-incr.target", c}}));
  }
  return bodies;
}

}  // namespace mnk::test
