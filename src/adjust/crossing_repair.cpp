#include "adjust/crossing_repair.h"

#include <algorithm>

#include "mesh/self_intersection.h"

namespace mnk::adjust {

namespace {

constexpr double kFirstRadius = 5.0, kLastRadius = 80.0;  // mm
constexpr int kShareBisections = 6;  // the share of the change is found to 1/64

// The change made locally uniform within `radius` of the vertices of `pairs`' faces.
MatrixX3d uniform_near(const MatrixX3d& V0, const MatrixX3d& D, const MatrixX3i& F,
                       const std::vector<std::pair<int32_t, int32_t>>& pairs, double radius, int& moved) {
  std::vector<int32_t> seeds;
  for (const auto& [f, g] : pairs)
    for (int k = 0; k < 3; ++k) seeds.push_back(F(f, k)), seeds.push_back(F(g, k));
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  // Distance of every vertex to the nearest seed, on the input body.
  const Eigen::Index n = V0.rows();
  Eigen::VectorXd near = Eigen::VectorXd::Constant(n, INFINITY);
  for (Eigen::Index v = 0; v < n; ++v)
    for (int32_t s : seeds) near[v] = std::min(near[v], (V0.row(v) - V0.row(s)).squaredNorm());
  near = near.cwiseSqrt();
  std::vector<int32_t> region, pool;  // blended vertices; the vertices they average over
  for (Eigen::Index v = 0; v < n; ++v) {
    if (near[v] <= 2 * radius) region.push_back(static_cast<int32_t>(v));
    if (near[v] <= 3 * radius) pool.push_back(static_cast<int32_t>(v));
  }
  MatrixX3d out = D;
  const double r2 = radius * radius;
  for (int32_t v : region) {
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    int count = 0;
    for (int32_t u : pool)
      if ((V0.row(u) - V0.row(v)).squaredNorm() <= r2) sum += D.row(u), ++count;
    // 1 within `radius` of a seed, falling linearly to 0 at twice that.
    const double w = std::clamp(2.0 - near[v] / radius, 0.0, 1.0);
    out.row(v) = (1 - w) * D.row(v) + w * sum / count;
  }
  moved = static_cast<int>(region.size());
  return out;
}

}  // namespace

CrossingRepair repair_introduced_crossings(const MatrixX3d& V0, const MatrixX3d& V, const MatrixX3i& F,
                                           const std::vector<std::pair<int32_t, int32_t>>& input_pairs,
                                           std::vector<std::pair<int32_t, int32_t>> introduced) {
  CrossingRepair out;
  out.V = V;
  if (introduced.empty()) return out;
  const MatrixX3d D = V - V0;
  const double floor = V.col(1).minCoeff();
  for (double radius = kFirstRadius; radius <= kLastRadius; radius *= 2) {
    MatrixX3d R = V0 + uniform_near(V0, D, F, introduced, radius, out.vertices_moved);
    R.col(1).array() += floor - R.col(1).minCoeff();
    const auto left = introduced_intersections(input_pairs, self_intersections(R, F));
    out.V = std::move(R);
    out.radius = radius;
    out.left = static_cast<int>(left.size());
    if (left.empty()) break;
    // Repair what is left (new pairs included) from the same change, with a larger radius.
    for (const auto& p : left)
      if (!std::binary_search(introduced.begin(), introduced.end(), p)) introduced.insert(std::upper_bound(introduced.begin(), introduced.end(), p), p);
  }
  if (out.left == 0) return out;
  // Still crossing: the largest share of the repaired change that does not cross (bisection).
  const MatrixX3d R = out.V - V0;
  double lo = 0, hi = 1;
  for (int b = 0; b < kShareBisections; ++b) {
    const double mid = 0.5 * (lo + hi);
    MatrixX3d T = V0 + mid * R;
    T.col(1).array() += V0.col(1).minCoeff() - T.col(1).minCoeff();
    (introduced_intersections(input_pairs, self_intersections(T, F)).empty() ? lo : hi) = mid;
  }
  out.V = V0 + lo * R;
  out.V.col(1).array() += V0.col(1).minCoeff() - out.V.col(1).minCoeff();
  out.share = lo;
  out.left = 0;
  return out;
}

}  // namespace mnk::adjust
