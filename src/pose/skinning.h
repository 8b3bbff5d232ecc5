// Skinning: each body vertex follows the rigid motions of the bones that weigh it, blended
// either linearly (LBS: the weighted mean of the bones' 3x4 matrices) or as dual quaternions
// (DQS: the normalised weighted sum of the bones' unit dual quaternions, which blends
// rotations without the volume loss of LBS at bent joints). Either way the result per vertex is
// one 3x4 matrix, so for fixed bone motions the posed body is linear in the rest vertices:
// posed_v = M_v [rest_v; 1]. The comparison and the default: docs/skeleton.md.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "mesh/tri_mesh.h"
#include "skeleton/skin_weights.h"

namespace mnk::pose {

enum class Skinning { LinearBlend = 0, DualQuaternion = 1 };

using Affine34 = Eigen::Matrix<double, 3, 4>;

// One matrix per vertex of `weights`; `bones` holds each bone's rest -> posed rigid motion.
std::vector<Affine34> blend_transforms(const skeleton::SkinWeights& weights, const std::vector<Eigen::Isometry3d>& bones,
                                       Skinning method);

// M_v [V_v; 1] for every vertex; InvalidInputError when the counts differ.
MatrixX3d apply_transforms(const std::vector<Affine34>& M, const MatrixX3d& V);
// The inverse map: V_v = M_v^-1 (P_v - t_v). InvalidInputError when the counts differ;
// SolverError when a matrix is singular.
MatrixX3d apply_inverse_transforms(const std::vector<Affine34>& M, const MatrixX3d& P);

}  // namespace mnk::pose
