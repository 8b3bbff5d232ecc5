// The derivative of a posed body in its rest body, for the measurement-driven adjustment: a
// gradient in the posed vertices (d value / d P) becomes one in the rest vertices (d value / d x).
//
// For the bone rotations held fixed, posing is affine in the rest vertices:
//   P_v = A_v x_v + t_v + shift,
// A_v the rotation part of the vertex's blended transform, t_v linear in the bones' translations
// (skinning.h TranslationBlend), each bone's translation linear in the rest joints down its chain
// (place_bones: t_b = posed_head_b - D_b h_b), the joints linear in the rest vertices (the joint
// regressor), and keep_floor's shift the rest body's lowest height minus the posed body's. The
// derivative here is exact for that map (Poser::pose_with_rotations_of; tests/pose).
//
// What it leaves out: the rotations move with the body too (an aim rule turns a bone onto a fixed
// direction from its own joints; a frame follows its joints). For the adjustment's Gauss–Newton
// this is a Jacobian that is exact for fixed rotations: a change along a bone keeps its
// direction, a change across it turns the bone by (change / bone length), which the next step's
// pose corrects (docs/adjustment.md measures the difference on the protocol items).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pose/pose.h"
#include "pose/skinning.h"

namespace mnk::pose {

class PoseDerivative {
 public:
  // `poser` must outlive this object. InvalidInputError for a body placed at an H-point (the
  // placement then follows the posed hip joints, whose derivative is not taken here).
  PoseDerivative(const Poser& poser, PosedBody posed, Skinning skinning);

  // (vertex, d value / d posed vertex) terms in, (vertex, d value / d rest vertex) terms
  // appended to the outputs (unsorted; a vertex may repeat).
  void pull_back(const std::vector<int32_t>& vertex, const std::vector<Eigen::Vector3d>& d,
                 std::vector<int32_t>& rest_vertex, std::vector<Eigen::Vector3d>& rest_d) const;

  const PosedBody& posed() const { return posed_; }

 private:
  const Poser& poser_;
  PosedBody posed_;
  TranslationBlend blend_;
};

}  // namespace mnk::pose
