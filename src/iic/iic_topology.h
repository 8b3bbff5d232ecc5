// Everything IIC decoding needs that depends only on the mesh connectivity, computed once:
// the edge/face adjacency, the dual edges, a spanning tree of the dual graph, and the
// factorized systems for the default gauge (face 0's frame and vertex 0's position fixed),
// including the face system of the refinement iterations. Immutable after construction, so one
// object may be shared by any number of threads and decoders.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "iic/systems.h"
#include "mesh/topology.h"

namespace mnk::iic {

// One step of a breadth-first walk of the dual graph: `face` is reached from `parent` over dual
// edge `dual` (index into IicTopology::dual()); `face_is_L` says whether `face` is its L side.
struct TreeStep {
  int32_t face, parent, dual;
  bool face_is_L;
};

class IicTopology {
 public:
  // Default weight of the refinement's pull toward the current frames (see DecodeOptions).
  static constexpr double kDefaultRefineWeight = 1.0;

  // TopologyError when the faces are not edge-connected or a vertex belongs to no face; the
  // Topology constructor's errors for non-manifold or inconsistently oriented meshes.
  IicTopology(const MatrixX3i& F, Eigen::Index n_vertices);

  const Topology& topology() const { return topology_; }
  const std::vector<DualEdge>& dual() const { return dual_; }
  // Dual edges at each face: dual_of_face()[3f + k] for face f's edge k, -1 on the boundary.
  const std::vector<int32_t>& dual_of_face() const { return dual_of_face_; }

  // Breadth-first spanning tree of the dual graph from `root` (cached for face 0).
  std::vector<TreeStep> spanning_tree(int32_t root) const;
  const std::vector<TreeStep>& default_tree() const { return default_tree_; }

  const FaceSystem& default_faces() const { return *default_faces_; }
  const FaceSystem& default_refine_faces() const { return *default_refine_faces_; }
  const VertexSystem& default_vertices() const { return *default_vertices_; }

  static Pattern default_pattern() { return Pattern{{0}, {}, {}, 0.0}; }

 private:
  Topology topology_;
  std::vector<DualEdge> dual_;
  std::vector<int32_t> dual_of_face_;
  std::vector<TreeStep> default_tree_;
  std::unique_ptr<FaceSystem> default_faces_, default_refine_faces_;
  std::unique_ptr<VertexSystem> default_vertices_;
};

}  // namespace mnk::iic
