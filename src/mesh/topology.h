// Edge and face adjacency of a consistently oriented, edge-manifold triangle mesh.
// IIC, spectra and measurement all index their per-edge data by Topology::edges.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk {

using MatrixX2i = Eigen::Matrix<int32_t, Eigen::Dynamic, 2, Eigen::RowMajor>;

class Topology {
 public:
  // Throws MeshError when an edge has more than two faces, when the two faces of an edge
  // disagree on orientation, or when a face repeats a corner; InvalidInputError when an index
  // is outside [0, n_vertices).
  Topology(const MatrixX3i& F, Eigen::Index n_vertices);

  Eigen::Index vertex_count() const { return n_vertices_; }
  Eigen::Index face_count() const { return F_.rows(); }
  Eigen::Index edge_count() const { return edges_.rows(); }

  const MatrixX3i& faces() const { return F_; }
  // #E by 2, edges(e,0) < edges(e,1); sorted lexicographically.
  const MatrixX2i& edges() const { return edges_; }
  // #E by 2: edge_faces(e,0) is the face in which the edge runs edges(e,0) -> edges(e,1),
  // edge_faces(e,1) the face in which it runs back; -1 where there is no such face (boundary).
  const MatrixX2i& edge_faces() const { return edge_faces_; }
  // #F by 3: face_edges(f,k) is the edge from corner k to corner (k+1) % 3.
  const MatrixX3i& face_edges() const { return face_edges_; }

  bool is_boundary_edge(Eigen::Index e) const {
    return edge_faces_(e, 0) < 0 || edge_faces_(e, 1) < 0;
  }
  Eigen::Index boundary_edge_count() const;

  // Boundary loops as vertex cycles, each following the boundary half-edges' direction.
  std::vector<std::vector<int32_t>> boundary_loops() const;

  // Vertex neighbours in CSR form: neighbours of v are adj[adj_offsets[v] .. adj_offsets[v+1]).
  const std::vector<int32_t>& vertex_adjacency_offsets() const { return adj_offsets_; }
  const std::vector<int32_t>& vertex_adjacency() const { return adj_; }

  // Euler characteristic V - E + F over vertices that some face uses.
  int64_t euler_characteristic() const;

 private:
  Eigen::Index n_vertices_;
  MatrixX3i F_;
  MatrixX2i edges_;
  MatrixX2i edge_faces_;
  MatrixX3i face_edges_;
  std::vector<int32_t> adj_offsets_;
  std::vector<int32_t> adj_;
};

}  // namespace mnk
