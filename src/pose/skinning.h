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

// The same blend one vertex at a time, for bone motions fixed at construction: the posing's
// derivative (pose_derivative.h) re-blends only the vertices a gradient touches. `weights` must
// outlive it (it keeps a pointer; the bones' motions are copied).
class VertexBlend {
 public:
  VertexBlend(const skeleton::SkinWeights& weights, const std::vector<Eigen::Isometry3d>& bones, Skinning method);
  Affine34 at(std::size_t v) const;

 private:
  const skeleton::SkinWeights* weights_;
  Skinning method_;
  std::vector<Affine34> matrices_;                  // LBS: each bone's 3x4 motion
  std::vector<Eigen::Vector4d> real_, dual_;        // DQS: each bone's unit dual quaternion
};

// For fixed bone rotations, a vertex's blended translation (the last column of its M_v) is
// linear in the bones' translations: t_v = sum_b T_vb t_b. The posing's derivative
// (pose_derivative.h) needs the transposed map. LBS: T_vb = w_vb I. DQS: with r the blend's
// real part before normalising and q_b = r_b conj(r) = (w, u), T_vb = s_b (w I - [u]x) / |r|^2,
// s_b the signed weight the blend gives bone b (q and -q are one rotation). Either way the T_vb
// of a vertex sum to I, so a translation of every bone moves every vertex alike.
class TranslationBlend {
 public:
  TranslationBlend(const skeleton::SkinWeights& weights, const std::vector<Eigen::Isometry3d>& bones, Skinning method);
  // out[b] += T_vb^T g for every bone b weighing vertex v (out has one entry per bone).
  void add_transposed(std::size_t v, const Eigen::Vector3d& g, std::vector<Eigen::Vector3d>& out) const;

 private:
  const skeleton::SkinWeights& weights_;
  Skinning method_;
  std::vector<Eigen::Quaterniond> rotations_;  // per bone, as the DQS blend takes them
};

// M_v [V_v; 1] for every vertex; InvalidInputError when the counts differ.
MatrixX3d apply_transforms(const std::vector<Affine34>& M, const MatrixX3d& V);
// The inverse map: V_v = M_v^-1 (P_v - t_v). InvalidInputError when the counts differ;
// SolverError when a matrix is singular.
MatrixX3d apply_inverse_transforms(const std::vector<Affine34>& M, const MatrixX3d& P);

}  // namespace mnk::pose
