// The vertex system of eq. 4.6: minimize over positions
//   sum over faces f, corners k ||v_{k+1} - v_k - X_f d_fk||^2 + sum over soft vertices w ||v - p||^2
// with hard vertices fixed, where d_fk is the edge vector of face f laid out from its lengths
// (geometry.h local_edge_vectors) and X_f the orthonormalized frame. The matrix is the
// VertexSystem's, factorized once per pattern.
#pragma once

#include <array>
#include <vector>

#include "iic/systems.h"
#include "linalg/sparse_cholesky.h"
#include "mesh/tri_mesh.h"

namespace mnk::iic {

// Aligned with the VertexSystem's pattern: hard[i] for pattern.hard[i], soft[i] for pattern.soft[i].
struct PositionTargets {
  std::vector<Eigen::Vector3d> hard, soft;
};

MatrixX3d solve_vertices(const Topology& topology, const VertexSystem& system,
                         const std::vector<Eigen::Matrix3d>& frames,
                         const std::vector<std::array<Eigen::Vector3d, 3>>& local_edges,
                         const PositionTargets& targets);

}  // namespace mnk::iic
