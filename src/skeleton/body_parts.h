// Body parts from the skin weights: each bone belongs to one part (by its name), and each body
// vertex to the part whose bones weigh it most. What a girth or breadth uses to leave out parts
// that do not belong to it (the chest girth never includes an arm, a thigh girth never the
// other thigh).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "skeleton/rig.h"
#include "skeleton/skin_weights.h"

namespace mnk::skeleton {

// Left (L) is the body's left, +x in the body frame.
enum class BodyPart : int8_t {
  Head = 0,   // head, jaw, eyes, face and tongue bones
  Neck,       // neck01..03
  Torso,      // root, spine01..05, pelvis.L/R, breast.L/R
  ShoulderL,  // clavicle, shoulder01
  ShoulderR,
  UpperArmL,  // upperarm01..02
  UpperArmR,
  ForearmL,   // lowerarm01..02
  ForearmR,
  HandL,      // wrist, metacarpals, fingers
  HandR,
  ThighL,     // upperleg01..02
  ThighR,
  ShankL,     // lowerleg01..02
  ShankR,
  FootL,      // foot, toes
  FootR,
};
inline constexpr int kBodyPartCount = 17;

// "head", "neck", "torso", "shoulder_l", "upper_arm_l", "forearm_l", "hand_l", "thigh_l",
// "shank_l", "foot_l" and the _r ones.
std::string_view body_part_name(BodyPart part);

// The part a bone belongs to, from its name; InvalidInputError for a bone of a limb part
// (arm, leg, ...) without a .L/.R side.
BodyPart bone_part(std::string_view bone_name);

struct BodyPartMap {
  std::vector<BodyPart> bone_part;    // #bones
  std::vector<BodyPart> vertex_part;  // #vertices: the part of largest summed weight
  // Summed weight of a part on a vertex (0..1).
  double part_weight(const SkinWeights& w, std::size_t v, BodyPart part) const;
};

BodyPartMap body_parts(const Rig& rig, const SkinWeights& weights);

}  // namespace mnk::skeleton
