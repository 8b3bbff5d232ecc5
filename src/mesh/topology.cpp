#include "mesh/topology.h"

#include <algorithm>
#include <array>
#include <string>

#include "core/error.h"

namespace mnk {

namespace {
struct HalfEdge {
  int32_t lo, hi;   // sorted endpoints
  int32_t face;
  int8_t corner;    // the half-edge runs from corner to corner+1
  bool forward;     // true when it runs lo -> hi
};
}  // namespace

Topology::Topology(const MatrixX3i& F, Eigen::Index n_vertices) : n_vertices_(n_vertices), F_(F) {
  const Eigen::Index nf = F.rows();
  // Half-edges grouped by their lower vertex with a counting sort, then each group (a vertex's
  // few edges to higher vertices) sorted by the upper one: the (lo, hi) order a comparison sort
  // gives, in linear time (the model's tapes build this topology when a model is opened).
  std::vector<int32_t> start(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int32_t a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < 0 || a >= n_vertices || b < 0 || b >= n_vertices)
        throw InvalidInputError("face " + std::to_string(f) + " has a vertex index outside [0, " +
                                std::to_string(n_vertices) + ")");
      if (a == b)
        throw MeshError("face " + std::to_string(f) + " repeats vertex " + std::to_string(a));
      ++start[static_cast<std::size_t>(std::min(a, b)) + 1];
    }
  }
  for (std::size_t v = 0; v + 1 < start.size(); ++v) start[v + 1] += start[v];
  std::vector<HalfEdge> he(static_cast<std::size_t>(nf) * 3);
  {
    std::vector<int32_t> next(start.begin(), start.end() - 1);
    for (Eigen::Index f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int32_t a = F(f, k), b = F(f, (k + 1) % 3);
        he[static_cast<std::size_t>(next[static_cast<std::size_t>(std::min(a, b))]++)] = {
            std::min(a, b), std::max(a, b), static_cast<int32_t>(f), static_cast<int8_t>(k), a < b};
      }
  }
  for (std::size_t v = 0; v + 1 < start.size(); ++v)
    for (auto i = static_cast<std::size_t>(start[v]) + 1; i < static_cast<std::size_t>(start[v + 1]); ++i)
      for (std::size_t j = i; j > static_cast<std::size_t>(start[v]) && he[j - 1].hi > he[j].hi; --j)
        std::swap(he[j - 1], he[j]);

  std::vector<std::array<int32_t, 4>> rows;  // lo, hi, face fwd, face back
  rows.reserve(he.size() / 2 + 1);
  face_edges_.setConstant(nf, 3, -1);
  for (std::size_t i = 0; i < he.size();) {
    std::size_t j = i;
    while (j < he.size() && he[j].lo == he[i].lo && he[j].hi == he[i].hi) ++j;
    if (j - i > 2)
      throw MeshError("edge (" + std::to_string(he[i].lo) + ", " + std::to_string(he[i].hi) +
                      ") has " + std::to_string(j - i) + " faces: the mesh is not edge-manifold");
    std::array<int32_t, 4> row{he[i].lo, he[i].hi, -1, -1};
    const auto e = static_cast<int32_t>(rows.size());
    for (std::size_t t = i; t < j; ++t) {
      int32_t& slot = he[t].forward ? row[2] : row[3];
      if (slot >= 0)
        throw MeshError("faces " + std::to_string(slot) + " and " + std::to_string(he[t].face) +
                        " traverse edge (" + std::to_string(row[0]) + ", " +
                        std::to_string(row[1]) + ") in the same direction: inconsistent orientation");
      slot = he[t].face;
      face_edges_(he[t].face, he[t].corner) = e;
    }
    rows.push_back(row);
    i = j;
  }

  const auto ne = static_cast<Eigen::Index>(rows.size());
  edges_.resize(ne, 2);
  edge_faces_.resize(ne, 2);
  for (Eigen::Index e = 0; e < ne; ++e) {
    edges_(e, 0) = rows[e][0];
    edges_(e, 1) = rows[e][1];
    edge_faces_(e, 0) = rows[e][2];
    edge_faces_(e, 1) = rows[e][3];
  }

  // Vertex adjacency from the (already sorted) edge list.
  std::vector<int32_t> degree(static_cast<std::size_t>(n_vertices), 0);
  for (Eigen::Index e = 0; e < ne; ++e) {
    ++degree[edges_(e, 0)];
    ++degree[edges_(e, 1)];
  }
  adj_offsets_.assign(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (Eigen::Index v = 0; v < n_vertices; ++v) adj_offsets_[v + 1] = adj_offsets_[v] + degree[v];
  adj_.resize(static_cast<std::size_t>(adj_offsets_.back()));
  std::vector<int32_t> fill(adj_offsets_.begin(), adj_offsets_.end() - 1);
  for (Eigen::Index e = 0; e < ne; ++e) {
    adj_[fill[edges_(e, 0)]++] = edges_(e, 1);
    adj_[fill[edges_(e, 1)]++] = edges_(e, 0);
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
