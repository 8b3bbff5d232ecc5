// Mesh checks that tolerate any input: the report says what is wrong instead of throwing.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "mesh/tri_mesh.h"

namespace mnk {

struct MeshReport {
  uint64_t vertex_count = 0, face_count = 0, edge_count = 0;
  uint64_t boundary_edge_count = 0, boundary_loop_count = 0;
  uint64_t nonmanifold_edge_count = 0, nonmanifold_vertex_count = 0;
  uint64_t inconsistent_edge_count = 0, degenerate_face_count = 0;
  uint64_t nonfinite_vertex_count = 0, isolated_vertex_count = 0, component_count = 0;
  int64_t euler_characteristic = 0;
  int64_t genus = -1;  // total genus of a closed oriented manifold, else -1
  bool is_manifold = false, is_oriented = false, is_watertight = false;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero(), bbox_max = Eigen::Vector3d::Zero();
};

// Indices must be in range (check_indices_and_finite without the finiteness part is enough);
// out-of-range indices throw InvalidInputError.
MeshReport validate_mesh(const TriMesh& mesh);

// Axis-aligned bounding box of the finite vertices; zero box for an empty mesh.
void bounding_box(const MatrixX3d& V, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

}  // namespace mnk
