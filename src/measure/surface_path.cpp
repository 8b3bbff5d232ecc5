#include "measure/surface_path.h"

#include <algorithm>
#include <cmath>

#include "measure/golden_section.h"

namespace mnk::measure {

namespace {

bool contains(const std::vector<int32_t>& sorted, int32_t f) {
  return std::binary_search(sorted.begin(), sorted.end(), f);
}

double point_segment_distance(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              double& t) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

int32_t other_face(const Topology& topo, int32_t e, int32_t f) {
  const auto& ef = topo.edge_faces();
  return ef(e, 0) == f ? ef(e, 1) : ef(e, 0);
}

// The crossing segment of face f (endpoints on its two crossed edges); false when not crossed.
bool face_segment(const MatrixX3d& V, const MatrixX3i& F, const Plane& p, int32_t f, int ks[2],
                  Eigen::Vector3d& s0, Eigen::Vector3d& s1) {
  if (crossed_edges(V, F, p, f, ks) != 2) return false;
  s0 = edge_crossing(V, p, F(f, ks[0]), F(f, (ks[0] + 1) % 3));
  s1 = edge_crossing(V, p, F(f, ks[1]), F(f, (ks[1] + 1) % 3));
  return true;
}

}  // namespace

std::vector<int32_t> face_neighbourhood(const Topology& topo, int32_t f) {
  const auto& F = topo.faces();
  std::vector<int32_t> out{f};
  // Faces around each corner: walk the vertex adjacency's edges' faces.
  const auto& off = topo.vertex_adjacency_offsets();
  const auto& adj = topo.vertex_adjacency();
  const auto& E = topo.edges();
  const auto& EF = topo.edge_faces();
  for (int k = 0; k < 3; ++k) {
    const int32_t v = F(f, k);
    for (int32_t i = off[v]; i < off[v + 1]; ++i) {
      const int32_t u = adj[i];
      // Find edge (min, max) by binary search in the sorted edge list.
      const int32_t lo = std::min(u, v), hi = std::max(u, v);
      Eigen::Index l = 0, r = E.rows();
      while (l < r) {
        const Eigen::Index m = (l + r) / 2;
        if (E(m, 0) < lo || (E(m, 0) == lo && E(m, 1) < hi)) l = m + 1; else r = m;
      }
      if (l < E.rows() && E(l, 0) == lo && E(l, 1) == hi)
        for (int s = 0; s < 2; ++s)
          if (EF(l, s) >= 0) out.push_back(EF(l, s));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

PathResult plane_arc_length(const MatrixX3d& V, const Topology& topo, const Plane& plane,
                            const SurfaceAnchor& a, const SurfaceAnchor& b, double cap, bool record) {
  const auto& F = topo.faces();
  const auto& FE = topo.face_edges();
  // Start on the crossing segment nearest a among a's faces.
  int32_t f0 = -1;
  int k0[2] = {0, 0};
  double best = INFINITY;
  Eigen::Vector3d start;
  for (int32_t f : a.faces) {
    int ks[2];
    Eigen::Vector3d s0, s1;
    if (!face_segment(V, F, plane, f, ks, s0, s1)) continue;
    double t;
    const double d = point_segment_distance(a.p, s0, s1, t);
    if (d < best) {
      best = d, f0 = f, k0[0] = ks[0], k0[1] = ks[1];
      start = s0 + t * (s1 - s0);
    }
  }
  PathResult r;
  if (f0 < 0) {
    r.why = "the section plane does not pass through the first point's faces";
    return r;
  }
  double result = INFINITY;
  bool hit_boundary = false;
  std::vector<std::array<int32_t, 2>> edges;  // record: this direction's crossings so far
  for (int dir = 0; dir < 2; ++dir) {
    edges.clear();
    std::size_t found_edges = 0;
    // Leave f0 through its crossed edge k0[dir]; the segment's end on that edge is s(dir).
    int32_t f = f0;
    int k = k0[dir];
    Eigen::Vector3d s0, s1;
    int ks[2];
    face_segment(V, F, plane, f0, ks, s0, s1);
    Eigen::Vector3d prev = start;
    double len = best;  // a is (up to rounding) on the plane: best is ~0
    double found = INFINITY;
    bool inside_b = false;
    for (Eigen::Index step = 0; step <= F.rows() && len < std::min(cap, result); ++step) {
      // The segment in f runs from prev to the crossing on edge k.
      const Eigen::Vector3d next = edge_crossing(V, plane, F(f, k), F(f, (k + 1) % 3));
      if (contains(b.faces, f)) {
        inside_b = true;
        double t;
        const double d = point_segment_distance(b.p, prev, next, t);
        const double here = len + t * (next - prev).norm() + d;
        if (here < found) found = here, found_edges = edges.size() + 1;
      } else if (inside_b) {
        break;  // left b's faces: the best point along this direction is known
      }
      if (record) edges.push_back({F(f, k), F(f, (k + 1) % 3)});
      len += (next - prev).norm();
      prev = next;
      const int32_t e = FE(f, k);
      const int32_t g = other_face(topo, e, f);
      if (g < 0) {
        hit_boundary = true;
        break;
      }
      if (g == f0) break;  // around the loop without meeting b
      crossed_edges(V, F, plane, g, ks);
      k = FE(g, ks[0]) == e ? ks[1] : ks[0];
      f = g;
    }
    if (found < result && record) r.crossings.assign(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(found_edges));
    result = std::min(result, found);
  }
  if (std::isfinite(result)) {
    r.ok = true;
    r.length = result;
    if (record) r.plane = plane;
  } else {
    r.why = hit_boundary ? "the surface path runs into the mesh boundary"
                         : "no section arc of the plane joins the two points";
  }
  return r;
}

PathResult shortest_plane_path(const MatrixX3d& V, const Topology& topo, const SurfaceAnchor& a,
                               const SurfaceAnchor& b, const Eigen::Vector3d& normal, bool record) {
  const Eigen::Vector3d chord = b.p - a.p;
  const double L = chord.norm();
  PathResult r;
  if (L < 1e-9) {
    r.ok = true;
    return r;
  }
  const Eigen::Vector3d t = chord / L;
  // Reference plane: contains the chord and the surface normal (its normal is t x normal).
  Eigen::Vector3d e1 = t.cross(normal);
  if (e1.norm() < 1e-6) e1 = t.cross(std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  e1.normalize();
  const Eigen::Vector3d e2 = t.cross(e1);
  const Eigen::Vector3d mid = 0.5 * (a.p + b.p);
  const double cap = std::max(4.0 * L, L + 100.0);
  auto plane_at = [&](double phi) {
    Plane p;
    p.n = std::cos(phi) * e1 + std::sin(phi) * e2;
    p.c = p.n.dot(mid);
    return p;
  };
  auto eval = [&](double phi, PathResult& out) {
    out = plane_arc_length(V, topo, plane_at(phi), a, b, cap);
    return out.ok ? out.length : INFINITY;
  };
  // Coarse scan of the pencil over +-72 degrees around the normal section, then golden section
  // on the bracket of the best sample.
  constexpr int kScan = 13;
  const double span = 0.4 * M_PI;
  double best_phi = 0, best_len = INFINITY;
  PathResult best_res, tmp;
  for (int i = 0; i < kScan; ++i) {
    const double phi = -span + 2 * span * i / (kScan - 1);
    const double len = eval(phi, tmp);
    if (len < best_len) best_len = len, best_phi = phi, best_res = tmp;
    if (!tmp.ok && r.why.empty()) r.why = tmp.why;
  }
  if (!std::isfinite(best_len)) return r;
  const double step = 2 * span / (kScan - 1);
  refine_golden_section(eval, best_phi - step, best_phi + step, 12, 1.0, best_phi, best_len, best_res);  // 24 deg -> 0.08 deg
  if (!record) return best_res;
  // The same section again, recording its crossings, and whether the length is stationary in
  // the plane's angle there (a smooth minimum) or the minimum sits on a jump of the length (the
  // walk changes its route), where holding the angle fixed does not give the derivative.
  PathResult out = plane_arc_length(V, topo, plane_at(best_phi), a, b, cap, true);
  constexpr double kDelta = 1e-4, kMaxSlope = 0.5;  // rad; mm per rad
  PathResult side;
  for (double s : {-kDelta, kDelta})
    if (!(std::abs(eval(best_phi + s, side) - best_len) <= kMaxSlope * kDelta)) out.stationary = false;
  return out;
  return best_res;
}

}  // namespace mnk::measure
