// LBS against DQS on the template in every posture: the enclosed volume change, and the
// self-intersections of the thigh/trunk region (pairs of triangles of the trunk and thigh parts
// that share no vertex and cross each other; exact segment-triangle tests over a uniform grid).
// The figures of docs/skeleton.md. Run: build/bench/skinning_eval
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include "body/template.h"
#include "measure/volume.h"
#include "pose/pose.h"
#include "support/test_data.h"

namespace {

using mnk::MatrixX3d;
using mnk::MatrixX3i;
using Eigen::Vector3d;

// Does segment pq cross triangle abc (proper crossing, Moller-Trumbore)?
bool segment_hits(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d d = q - p, e1 = b - a, e2 = c - a;
  const Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return false;
  const Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const Vector3d qv = s.cross(e1);
  const double v = d.dot(qv) / det;
  if (v < 0 || u + v > 1) return false;
  const double t = e2.dot(qv) / det;
  return t >= 0 && t <= 1;
}

bool triangles_cross(const MatrixX3d& V, const MatrixX3i& F, int f, int g) {
  Vector3d A[3], B[3];
  for (int k = 0; k < 3; ++k) A[k] = V.row(F(f, k)).transpose(), B[k] = V.row(F(g, k)).transpose();
  for (int k = 0; k < 3; ++k)
    if (segment_hits(A[k], A[(k + 1) % 3], B[0], B[1], B[2]) || segment_hits(B[k], B[(k + 1) % 3], A[0], A[1], A[2]))
      return true;
  return false;
}

// Crossing pairs among `faces` (cell: grid size in mm).
long count_crossings(const MatrixX3d& V, const MatrixX3i& F, const std::vector<int>& faces, double cell) {
  std::unordered_map<long long, std::vector<int>> grid;
  auto key = [](long long x, long long y, long long z) { return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL); };
  for (int f : faces) {
    Vector3d lo = V.row(F(f, 0)).transpose(), hi = lo;
    for (int k = 1; k < 3; ++k) lo = lo.cwiseMin(V.row(F(f, k)).transpose()), hi = hi.cwiseMax(V.row(F(f, k)).transpose());
    for (long long x = std::floor(lo.x() / cell); x <= std::floor(hi.x() / cell); ++x)
      for (long long y = std::floor(lo.y() / cell); y <= std::floor(hi.y() / cell); ++y)
        for (long long z = std::floor(lo.z() / cell); z <= std::floor(hi.z() / cell); ++z) grid[key(x, y, z)].push_back(f);
  }
  std::vector<std::pair<int, int>> pairs;
  for (auto& [k, list] : grid)
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        int f = list[i], g = list[j];
        if (f > g) std::swap(f, g);
        bool shares = false;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) shares |= F(f, a) == F(g, b);
        if (!shares) pairs.emplace_back(f, g);
      }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  long n = 0;
  for (const auto& [f, g] : pairs) n += triangles_cross(V, F, f, g);
  return n;
}

}  // namespace

int main() {
  using namespace mnk;
  const body::Template t = body::load_template_geometry(test::shared_dir());
  const pose::Poser poser(test::shared_dir());
  const auto& parts = poser.body_rig().parts.vertex_part;
  std::vector<int> region;
  for (Eigen::Index f = 0; f < t.mesh.F.rows(); ++f) {
    bool in = true;
    for (int k = 0; k < 3; ++k) {
      const auto p = parts[static_cast<std::size_t>(t.mesh.F(f, k))];
      in &= p == skeleton::BodyPart::Torso || p == skeleton::BodyPart::ThighL || p == skeleton::BodyPart::ThighR;
    }
    if (in) region.push_back(static_cast<int>(f));
  }
  const double v0 = measure::enclosed_volume(t.mesh.V, t.mesh.F);
  std::printf("thigh/trunk region: %zu triangles; rest crossings %ld\n", region.size(),
              count_crossings(t.mesh.V, t.mesh.F, region, 20.0));
  std::printf("| posture | LBS volume | DQS volume | LBS crossings | DQS crossings |\n|---|---|---|---|---|\n");
  for (const auto& posture : pose::builtin_postures()) {
    double vol[2];
    long cross[2];
    for (int s = 0; s < 2; ++s) {
      pose::PoseOptions o;
      o.skinning = static_cast<pose::Skinning>(s);
      const MatrixX3d V = poser.pose(t.mesh.V, posture, {}, o).V;
      vol[s] = 100.0 * (measure::enclosed_volume(V, t.mesh.F) / v0 - 1.0);
      cross[s] = count_crossings(V, t.mesh.F, region, 20.0);
    }
    std::printf("| %s | %+.2f%% | %+.2f%% | %ld | %ld |\n", posture.name.c_str(), vol[0], vol[1], cross[0], cross[1]);
  }
  return 0;
}
