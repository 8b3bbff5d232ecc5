#include "measure/slice.h"

#include <cmath>

#include "measure/gradient.h"
#include "measure/hull.h"

namespace mnk::measure {

Eigen::Vector3d Plane::u() const {
  // The world axis least aligned with n, made orthogonal to it.
  Eigen::Index k;
  n.cwiseAbs().minCoeff(&k);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[k] = 1.0;
  return (e - n.dot(e) * n).normalized();
}

Eigen::Vector3d Plane::w() const { return n.cross(u()); }

void SliceScratch::begin(std::size_t n_faces) {
  if (stamp.size() != n_faces) {
    stamp.assign(n_faces, 0);
    current = 0;
  }
  if (++current == 0) {  // wrapped: reset
    std::fill(stamp.begin(), stamp.end(), 0);
    current = 1;
  }
}

Eigen::Vector3d edge_crossing(const MatrixX3d& V, const Plane& p, int32_t a, int32_t b) {
  // Parametrize from the lower index so that both faces of an edge get the same point.
  if (a > b) std::swap(a, b);
  const Eigen::Vector3d xa = V.row(a).transpose(), xb = V.row(b).transpose();
  const double da = p.distance(xa), db = p.distance(xb);
  const double t = da / (da - db);
  return xa + t * (xb - xa);
}

int crossed_edges(const MatrixX3d& V, const MatrixX3i& F, const Plane& p, Eigen::Index f, int k_out[2]) {
  bool s[3];
  for (int k = 0; k < 3; ++k) s[k] = positive_side(p, V.row(F(f, k)).transpose());
  int n = 0;
  for (int k = 0; k < 3; ++k)
    if (s[k] != s[(k + 1) % 3]) k_out[n++] = k;
  return n;
}

namespace {

int32_t other_face(const Topology& topo, int32_t e, int32_t f) {
  const auto& ef = topo.edge_faces();
  return ef(e, 0) == f ? ef(e, 1) : ef(e, 0);
}

// Walks from face f0 leaving through its local edge k0, appending crossing points, until it
// returns to f0 (true) or hits the boundary (false). Marks the faces it passes.
bool walk(const MatrixX3d& V, const Topology& topo, const Plane& p, int32_t f0, int k0,
          std::vector<Eigen::Vector3d>& out, std::vector<std::array<int32_t, 2>>& edges, SliceScratch& scratch) {
  const auto& F = topo.faces();
  const auto& FE = topo.face_edges();
  int32_t f = f0;
  int k = k0;
  for (Eigen::Index step = 0; step <= F.rows(); ++step) {
    const int32_t e = FE(f, k);
    out.push_back(edge_crossing(V, p, F(f, k), F(f, (k + 1) % 3)));
    edges.push_back({F(f, k), F(f, (k + 1) % 3)});
    const int32_t g = other_face(topo, e, f);
    if (g < 0) return false;
    if (g == f0) return true;
    scratch.stamp[g] = scratch.current;
    int ks[2];
    crossed_edges(V, F, p, g, ks);
    // Leave g through the crossed edge that is not e.
    k = FE(g, ks[0]) == e ? ks[1] : ks[0];
    f = g;
  }
  return false;  // unreachable on a manifold: every face is passed at most once
}

}  // namespace

std::vector<SliceLoop> slice_loops(const MatrixX3d& V, const Topology& topo, const Plane& p,
                                   const std::vector<int32_t>& candidates, SliceScratch& scratch) {
  const auto& F = topo.faces();
  scratch.begin(static_cast<std::size_t>(F.rows()));
  std::vector<SliceLoop> loops;
  auto visit = [&](int32_t f) {
    if (scratch.stamp[f] == scratch.current) return;
    int ks[2];
    if (crossed_edges(V, F, p, f, ks) != 2) return;
    scratch.stamp[f] = scratch.current;
    SliceLoop loop;
    if (!walk(V, topo, p, f, ks[1], loop.points, loop.edges, scratch)) {
      // Open: walk the other way from f and prepend, so the points stay in order.
      std::vector<Eigen::Vector3d> back;
      std::vector<std::array<int32_t, 2>> back_edges;
      walk(V, topo, p, f, ks[0], back, back_edges, scratch);
      loop.points.insert(loop.points.begin(), back.rbegin(), back.rend());
      loop.edges.insert(loop.edges.begin(), back_edges.rbegin(), back_edges.rend());
      loop.closed = false;
    }
    loops.push_back(std::move(loop));
  };
  if (candidates.empty()) {
    // Whole mesh: one side test per vertex, then only faces with corners on both sides.
    std::vector<char> side(static_cast<std::size_t>(V.rows()));
    for (Eigen::Index v = 0; v < V.rows(); ++v) side[v] = positive_side(p, V.row(v).transpose());
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const char s0 = side[F(f, 0)];
      if (s0 == side[F(f, 1)] && s0 == side[F(f, 2)]) continue;
      visit(static_cast<int32_t>(f));
    }
  } else
    for (int32_t f : candidates) visit(f);
  return loops;
}

double planar_distance(const SliceLoop& loop, const Plane& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d u = p.u(), w = p.w();
  const Eigen::Vector2d q2(u.dot(q), w.dot(q));
  const std::size_t n = loop.points.size();
  if (n == 0) return INFINITY;
  bool inside = false;
  double best = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (j == 0 && !loop.closed) break;
    const Eigen::Vector2d a(u.dot(loop.points[i]), w.dot(loop.points[i]));
    const Eigen::Vector2d b(u.dot(loop.points[j]), w.dot(loop.points[j]));
    if ((a.y() > q2.y()) != (b.y() > q2.y()) &&
        q2.x() < a.x() + (q2.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q2 - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - q2).norm());
  }
  if (n == 1) best = (Eigen::Vector2d(u.dot(loop.points[0]), w.dot(loop.points[0])) - q2).norm();
  return inside && loop.closed ? 0.0 : best;
}

double hull_perimeter(const SliceLoop& loop, const Plane& p, int side) {
  const Eigen::Vector3d u = p.u(), w = p.w();
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(loop.points.size());
  auto add = [&](const Eigen::Vector3d& x) { pts.emplace_back(u.dot(x), w.dot(x)); };
  const std::size_t n = loop.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = loop.points[i];
    if (side == 0) {
      add(a);
      continue;
    }
    const Eigen::Vector3d& b = loop.points[(i + 1) % n];
    const double sa = side * a.x(), sb = side * b.x();
    if (sa >= 0) add(a);
    if ((sa >= 0) != (sb >= 0)) add(a + (sa / (sa - sb)) * (b - a));  // crossing of x = 0
  }
  return convex_hull_perimeter(std::move(pts));
}

std::vector<Eigen::Vector3d> hull_perimeter_gradient(const SliceLoop& loop, const Plane& p, int side) {
  // The points hull_perimeter builds, each with where it comes from: loop point i alone, or the
  // crossing of x = 0 between points i and i + 1 at fraction s.
  const Eigen::Vector3d u = p.u(), w = p.w();
  struct Origin {
    std::size_t i;
    double s;  // < 0: the loop point itself
  };
  std::vector<Eigen::Vector2d> pts;
  std::vector<Origin> from;
  auto add = [&](const Eigen::Vector3d& x, Origin o) {
    pts.emplace_back(u.dot(x), w.dot(x));
    from.push_back(o);
  };
  const std::size_t n = loop.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = loop.points[i];
    if (side == 0) {
      add(a, {i, -1});
      continue;
    }
    const Eigen::Vector3d& b = loop.points[(i + 1) % n];
    const double sa = side * a.x(), sb = side * b.x();
    if (sa >= 0) add(a, {i, -1});
    if ((sa >= 0) != (sb >= 0)) {
      const double s = sa / (sa - sb);
      add(a + s * (b - a), {i, s});
    }
  }
  const std::vector<Eigen::Vector2d> g2 = hull_perimeter_gradient(pts);
  std::vector<Eigen::Vector3d> g(n, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (g2[k].isZero()) continue;
    const Eigen::Vector3d gk = g2[k].x() * u + g2[k].y() * w;
    const Origin& o = from[k];
    if (o.s < 0) {
      g[o.i] += gk;
      continue;
    }
    // q = a + s (b - a), s = sa / (sa - sb), sa = side a.x: ds/da.x = -side sb / D^2,
    // ds/db.x = side sa / D^2.
    const std::size_t j = (o.i + 1) % n;
    const Eigen::Vector3d &a = loop.points[o.i], &b = loop.points[j];
    const double sa = side * a.x(), sb = side * b.x(), D = sa - sb;
    const double ds = gk.dot(b - a);
    g[o.i] += (1 - o.s) * gk;
    g[j] += o.s * gk;
    g[o.i].x() += ds * (-side * sb / (D * D));
    g[j].x() += ds * (side * sa / (D * D));
  }
  return g;
}

}  // namespace mnk::measure
