#include "mesh/topology.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace mnk {

Topology::Topology(const MatrixX3i& F, Eigen::Index n_vertices) : n_vertices_(n_vertices), F_(F) {
  const Eigen::Index nf = F.rows();
  // Each half-edge is its id f * 3 + k (it runs from corner k of face f to corner k + 1), and
  // its endpoints are read from F when needed: a model's tapes build this topology when a model
  // is opened, and a fresh 4 KiB page costs 10-16 us to touch on the machines measured, so
  // the work arrays are kept few and small (4 bytes a half-edge; docs/model-format.md).
  const auto from = [&F](std::int32_t h) { return F(h / 3, h % 3); };
  const auto to = [&F](std::int32_t h) { return F(h / 3, (h % 3 + 1) % 3); };
  const auto lo = [&](std::int32_t h) { return std::min(from(h), to(h)); };
  const auto hi = [&](std::int32_t h) { return std::max(from(h), to(h)); };
  // Half-edges grouped by their lower vertex with a counting sort, then each group (a vertex's
  // few edges to higher vertices) sorted by the upper one, stably: the (lo, hi) order a
  // comparison sort gives, in linear time. After the placement end[v] is where group v ends
  // (it starts where group v - 1 ends).
  std::vector<int32_t> end(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int32_t a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < 0 || a >= n_vertices || b < 0 || b >= n_vertices)
        throw InvalidInputError("face " + std::to_string(f) + " has a vertex index outside [0, " +
                                std::to_string(n_vertices) + ")");
      if (a == b)
        throw MeshError("face " + std::to_string(f) + " repeats vertex " + std::to_string(a));
      ++end[static_cast<std::size_t>(std::min(a, b)) + 1];
    }
  }
  for (std::size_t v = 0; v + 1 < end.size(); ++v) end[v + 1] += end[v];
  std::vector<int32_t> he(static_cast<std::size_t>(nf) * 3);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const auto h = static_cast<int32_t>(f * 3 + k);
      he[static_cast<std::size_t>(end[static_cast<std::size_t>(lo(h))]++)] = h;
    }
  // Now end[v] is the end of group v; end[n_vertices] is unused.
  const auto group_begin = [&end](std::size_t v) { return v == 0 ? std::size_t{0} : static_cast<std::size_t>(end[v - 1]); };
  for (std::size_t v = 0; v < static_cast<std::size_t>(n_vertices); ++v)
    for (auto i = group_begin(v) + 1; i < static_cast<std::size_t>(end[v]); ++i)
      for (std::size_t j = i; j > group_begin(v) && hi(he[j - 1]) > hi(he[j]); --j) std::swap(he[j - 1], he[j]);

  // Runs of equal (lo, hi) are the edges: counted first, so the edge arrays are allocated once.
  Eigen::Index ne = 0;
  for (std::size_t i = 0; i < he.size(); ++i)
    if (i == 0 || lo(he[i]) != lo(he[i - 1]) || hi(he[i]) != hi(he[i - 1])) ++ne;
  edges_.resize(ne, 2);
  edge_faces_.resize(ne, 2);
  face_edges_.setConstant(nf, 3, -1);
  Eigen::Index e = 0;
  for (std::size_t i = 0; i < he.size(); ++e) {
    const int32_t a = lo(he[i]), b = hi(he[i]);
    std::size_t j = i;
    while (j < he.size() && lo(he[j]) == a && hi(he[j]) == b) ++j;
    if (j - i > 2)
      throw MeshError("edge (" + std::to_string(a) + ", " + std::to_string(b) + ") has " + std::to_string(j - i) +
                      " faces: the mesh is not edge-manifold");
    edges_(e, 0) = a;
    edges_(e, 1) = b;
    edge_faces_(e, 0) = edge_faces_(e, 1) = -1;
    for (std::size_t t = i; t < j; ++t) {
      const int32_t h = he[t], face = h / 3;
      int32_t& slot = from(h) < to(h) ? edge_faces_(e, 0) : edge_faces_(e, 1);
      if (slot >= 0)
        throw MeshError("faces " + std::to_string(slot) + " and " + std::to_string(face) + " traverse edge (" +
                        std::to_string(a) + ", " + std::to_string(b) + ") in the same direction: inconsistent orientation");
      slot = face;
      face_edges_(face, h % 3) = static_cast<int32_t>(e);
    }
    i = j;
  }

  // Vertex adjacency from the (already sorted) edge list, into the half-edge array's pages
  // (2 #E >= #half-edges entries; equal for a closed mesh).
  adj_offsets_.assign(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (Eigen::Index k = 0; k < ne; ++k) {
    ++adj_offsets_[static_cast<std::size_t>(edges_(k, 0)) + 1];
    ++adj_offsets_[static_cast<std::size_t>(edges_(k, 1)) + 1];
  }
  for (std::size_t v = 0; v + 1 < adj_offsets_.size(); ++v) adj_offsets_[v + 1] += adj_offsets_[v];
  adj_ = std::move(he);
  adj_.resize(static_cast<std::size_t>(adj_offsets_.back()));
  std::vector<int32_t>& fill = end;  // its values are no longer needed
  std::copy(adj_offsets_.begin(), adj_offsets_.end() - 1, fill.begin());
  for (Eigen::Index k = 0; k < ne; ++k) {
    adj_[static_cast<std::size_t>(fill[edges_(k, 0)]++)] = edges_(k, 1);
    adj_[static_cast<std::size_t>(fill[edges_(k, 1)]++)] = edges_(k, 0);
  }
  for (Eigen::Index v = 0; v < n_vertices; ++v)
    std::sort(adj_.begin() + adj_offsets_[v], adj_.begin() + adj_offsets_[v + 1]);
}

Eigen::Index Topology::boundary_edge_count() const {
  Eigen::Index n = 0;
  for (Eigen::Index e = 0; e < edge_count(); ++e) n += is_boundary_edge(e) ? 1 : 0;
  return n;
}

std::vector<std::vector<int32_t>> Topology::boundary_loops() const {
  // Boundary half-edges in face direction: next[a] = b. On a vertex-manifold boundary each
  // boundary vertex starts exactly one boundary half-edge.
  std::vector<int32_t> next(static_cast<std::size_t>(n_vertices_), -1);
  for (Eigen::Index e = 0; e < edge_count(); ++e) {
    if (edge_faces_(e, 0) >= 0 && edge_faces_(e, 1) < 0) next[edges_(e, 0)] = edges_(e, 1);
    if (edge_faces_(e, 1) >= 0 && edge_faces_(e, 0) < 0) next[edges_(e, 1)] = edges_(e, 0);
  }
  std::vector<std::vector<int32_t>> loops;
  std::vector<char> seen(next.size(), 0);
  for (std::size_t s = 0; s < next.size(); ++s) {
    if (next[s] < 0 || seen[s]) continue;
    std::vector<int32_t> loop;
    for (int32_t v = static_cast<int32_t>(s); v >= 0 && !seen[v]; v = next[v]) {
      seen[v] = 1;
      loop.push_back(v);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

int64_t Topology::euler_characteristic() const {
  std::vector<char> used(static_cast<std::size_t>(n_vertices_), 0);
  for (Eigen::Index f = 0; f < F_.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[F_(f, k)] = 1;
  int64_t nv = 0;
  for (char u : used) nv += u;
  return nv - static_cast<int64_t>(edge_count()) + static_cast<int64_t>(face_count());
}

}  // namespace mnk
