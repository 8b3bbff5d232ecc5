#include "mesh/validate.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.h"

namespace mnk {

namespace {

struct UnionFind {
  std::vector<int64_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int64_t find(int64_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int64_t a, int64_t b) { parent[find(a)] = find(b); }
};

struct HalfEdge {
  int32_t lo, hi, face;
  bool forward;
};

}  // namespace

void bounding_box(const MatrixX3d& V, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo.setConstant(INFINITY);
  hi.setConstant(-INFINITY);
  bool any = false;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    if (!V.row(v).allFinite()) continue;
    any = true;
    lo = lo.cwiseMin(V.row(v).transpose());
    hi = hi.cwiseMax(V.row(v).transpose());
  }
  if (!any) lo.setZero(), hi.setZero();
}

MeshReport validate_mesh(const TriMesh& mesh) {
  const auto nv = static_cast<int64_t>(mesh.V.rows());
  const auto nf = static_cast<int64_t>(mesh.F.rows());
  MeshReport r;
  r.vertex_count = static_cast<uint64_t>(nv);
  r.face_count = static_cast<uint64_t>(nf);
  for (int64_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw InvalidInputError("face " + std::to_string(f) + " uses vertex index " +
                                std::to_string(mesh.F(f, k)) + ", outside [0, " +
                                std::to_string(nv) + ")");

  for (int64_t v = 0; v < nv; ++v)
    if (!mesh.V.row(v).allFinite()) ++r.nonfinite_vertex_count;
  bounding_box(mesh.V, r.bbox_min, r.bbox_max);
  const double diag = (r.bbox_max - r.bbox_min).norm();
  const double area_eps = 1e-14 * diag * diag;

  // Half-edges grouped by undirected edge.
  std::vector<HalfEdge> he;
  he.reserve(static_cast<std::size_t>(nf) * 3);
  std::vector<char> used(static_cast<std::size_t>(nv), 0);
  for (int64_t f = 0; f < nf; ++f) {
    const int32_t a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    used[a] = used[b] = used[c] = 1;
    const bool repeated = a == b || b == c || a == c;
    double area = 0;
    if (!repeated) {
      const Eigen::Vector3d pa = mesh.V.row(a), pb = mesh.V.row(b), pc = mesh.V.row(c);
      area = 0.5 * (pb - pa).cross(pc - pa).norm();
    }
    if (repeated || !(area > area_eps)) ++r.degenerate_face_count;
    for (int k = 0; k < 3; ++k) {
      const int32_t s = mesh.F(f, k), t = mesh.F(f, (k + 1) % 3);
      if (s == t) continue;
      he.push_back({std::min(s, t), std::max(s, t), static_cast<int32_t>(f), s < t});
    }
  }
  for (char u : used) r.isolated_vertex_count += u ? 0 : 1;
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.face < y.face);
  });

  UnionFind boundary_graph(static_cast<std::size_t>(nv));
  std::vector<char> on_boundary(static_cast<std::size_t>(nv), 0);
  // Per vertex, pairs of its faces joined across a manifold edge: used to count fans.
  std::vector<std::vector<std::pair<int32_t, int32_t>>> joins(static_cast<std::size_t>(nv));
  for (std::size_t i = 0; i < he.size();) {
    std::size_t j = i;
    while (j < he.size() && he[j].lo == he[i].lo && he[j].hi == he[i].hi) ++j;
    ++r.edge_count;
    const std::size_t n = j - i;
    if (n == 1) {
      ++r.boundary_edge_count;
      boundary_graph.unite(he[i].lo, he[i].hi);
      on_boundary[he[i].lo] = on_boundary[he[i].hi] = 1;
    } else if (n == 2) {
      if (he[i].forward == he[i + 1].forward) ++r.inconsistent_edge_count;
      joins[he[i].lo].push_back({he[i].face, he[i + 1].face});
      joins[he[i].hi].push_back({he[i].face, he[i + 1].face});
    } else {
      ++r.nonmanifold_edge_count;
    }
    i = j;
  }

  // Boundary loops = connected components of the boundary-edge graph.
  std::vector<char> root_seen(static_cast<std::size_t>(nv), 0);
  for (int64_t v = 0; v < nv; ++v)
    if (on_boundary[v] && !root_seen[boundary_graph.find(v)]) {
      root_seen[boundary_graph.find(v)] = 1;
      ++r.boundary_loop_count;
    }

  // Fans: a vertex is manifold when its incident faces are connected through the manifold
  // edges at that vertex.
  std::vector<std::vector<int32_t>> vertex_faces(static_cast<std::size_t>(nv));
  for (int64_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      auto& list = vertex_faces[mesh.F(f, k)];
      if (list.empty() || list.back() != f) list.push_back(static_cast<int32_t>(f));
    }
  for (int64_t v = 0; v < nv; ++v) {
    const auto& faces = vertex_faces[v];
    if (faces.size() <= 1) continue;
    UnionFind fans(faces.size());
    auto local = [&](int32_t f) {
      return std::lower_bound(faces.begin(), faces.end(), f) - faces.begin();
    };
    for (const auto& [fa, fb] : joins[v]) fans.unite(local(fa), local(fb));
    std::size_t roots = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) roots += fans.find(i) == static_cast<int64_t>(i);
    if (roots > 1) ++r.nonmanifold_vertex_count;
  }

  // Components over the vertices used by faces.
  UnionFind comp(static_cast<std::size_t>(nv));
  for (int64_t f = 0; f < nf; ++f) {
    comp.unite(mesh.F(f, 0), mesh.F(f, 1));
    comp.unite(mesh.F(f, 1), mesh.F(f, 2));
  }
  std::vector<char> comp_seen(static_cast<std::size_t>(nv), 0);
  for (int64_t v = 0; v < nv; ++v)
    if (used[v] && !comp_seen[comp.find(v)]) {
      comp_seen[comp.find(v)] = 1;
      ++r.component_count;
    }

  int64_t used_count = 0;
  for (char u : used) used_count += u;
  r.euler_characteristic =
      used_count - static_cast<int64_t>(r.edge_count) + static_cast<int64_t>(nf);
  r.is_manifold = r.nonmanifold_edge_count == 0 && r.nonmanifold_vertex_count == 0;
  r.is_oriented = r.is_manifold && r.inconsistent_edge_count == 0;
  const bool closed = r.boundary_edge_count == 0 && nf > 0;
  if (r.is_oriented && closed) {
    const int64_t twice_genus = 2 * static_cast<int64_t>(r.component_count) - r.euler_characteristic;
    r.genus = twice_genus >= 0 && twice_genus % 2 == 0 ? twice_genus / 2 : -1;
  }
  r.is_watertight = r.is_oriented && closed && r.degenerate_face_count == 0 &&
                    r.nonfinite_vertex_count == 0;
  return r;
}

}  // namespace mnk
