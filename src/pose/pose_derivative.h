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
// Given the posture the body was posed in, it also takes the rotations' part: an aim rule turns
// its bone onto a fixed direction from two of the body's own joints, so the bones below turn as
// those joints move. That part is a forward difference in each coordinate of the joints the aims
// read (a few per posture), re-blending only the vertices a gradient touches that a turned bone
// weighs; the joints then carry it back to the rest vertices like the translations' part.
// Without the posture (the rotations held, as Poser::pose_with_rotations_of poses) the
// derivative is that of the held map, exact for it.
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
  // With the rotations' part: `posture` is the one `posed` was posed in, with no explicit
  // rotations or seat angles (InvalidInputError when its bone rotations on posed.rest differ
  // from posed's, or it has a rotate rule, whose frame-dependent part is not taken).
  PoseDerivative(const Poser& poser, PosedBody posed, Skinning skinning, const Posture& posture);

  // (vertex, d value / d posed vertex) terms in, (vertex, d value / d rest vertex) terms
  // appended to the outputs (unsorted; a vertex may repeat).
  void pull_back(const std::vector<int32_t>& vertex, const std::vector<Eigen::Vector3d>& d,
                 std::vector<int32_t>& rest_vertex, std::vector<Eigen::Vector3d>& rest_d) const;

  const PosedBody& posed() const { return posed_; }

 private:
  // The rotations' part: for each coordinate k of the joints the aims read, that joint index
  // and the blend with the bone motions after moving the coordinate by kAimStep.
  struct AimDifference {
    int joint = 0, axis = 0;
    VertexBlend blend;
  };
  // d P_v / d (coordinate k) for every k, into `out` (zeros when no bone that moves weighs v).
  void aim_differences(int32_t v, std::vector<Eigen::Vector3d>& out) const;

  const Poser& poser_;
  PosedBody posed_;
  TranslationBlend blend_;
  std::vector<AimDifference> aims_;
  std::vector<char> bone_moved_;  // per bone: some coordinate in aims_ moves it (turns or carries it)
};

}  // namespace mnk::pose
