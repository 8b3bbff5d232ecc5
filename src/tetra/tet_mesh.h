// A tetrahedral volume mesh (for FE work), as TetGen makes it from a closed body surface.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "mesh/tri_mesh.h"

namespace mnk::tetra {

using MatrixX4i = Eigen::Matrix<int32_t, Eigen::Dynamic, 4, Eigen::RowMajor>;

struct TetMesh {
  MatrixX3d V;          // #V by 3 node positions (the surface's units, mm for bodies)
  MatrixX4i T;          // #T by 4 corner indices; every tet positively oriented:
                        // (v1 - v0) . ((v2 - v0) x (v3 - v0)) > 0, as VTK_TETRA expects
  MatrixX3i boundary;   // #B by 3 boundary triangles (outward, counter-clockwise), may be empty

  std::size_t vertex_count() const { return static_cast<std::size_t>(V.rows()); }
  std::size_t tet_count() const { return static_cast<std::size_t>(T.rows()); }
};

// 6 x the signed volume of tet t: positive when positively oriented.
double tet_signed_volume6(const TetMesh& mesh, Eigen::Index t);

// Sum of the tets' volumes.
double total_volume(const TetMesh& mesh);

// Throws InvalidInputError when an index is out of range or a coordinate is not finite.
void check_tet_mesh(const TetMesh& mesh);

}  // namespace mnk::tetra
