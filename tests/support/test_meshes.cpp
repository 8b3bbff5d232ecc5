#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "support/test_data.h"

namespace mnk::test {

TriMesh icosphere(int subdivisions, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) m.V.row(i) = radius * v[i].transpose();
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) m.F.row(i) = f[i].transpose();
  return m;
}

TriMesh torus(int n_major, int n_minor, double R, double r, bool staggered) {
  TriMesh m;
  m.V.resize(n_major * n_minor, 3);
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const double shift = staggered ? 0.5 * (i % 2) : 0.0;
      const double u = 2 * M_PI * i / n_major, w = 2 * M_PI * (j + shift) / n_minor;
      m.V.row(i * n_minor + j) << (R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
          r * std::sin(w);
    }
  m.F.resize(2 * n_major * n_minor, 3);
  int k = 0;
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const int i1 = (i + 1) % n_major, j1 = (j + 1) % n_minor;
      const int a = i * n_minor + j, b = i1 * n_minor + j, c = i1 * n_minor + j1, d = i * n_minor + j1;
      if (staggered && i % 2 == 0) {  // ring i+1 is shifted forward: a-b-d and b-c-d are the short way
        m.F.row(k++) << a, b, d;
        m.F.row(k++) << b, c, d;
      } else {
        m.F.row(k++) << a, b, c;
        m.F.row(k++) << a, c, d;
      }
    }
  return m;
}

TriMesh grid(int n) {
  TriMesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.V.row(i * (n + 1) + j) << double(j) / n, double(i) / n, 0.0;
  m.F.resize(2 * n * n, 3);
  int k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.F.row(k++) << a, b, c;
      m.F.row(k++) << a, c, d;
    }
  return m;
}

}  // namespace mnk::test
