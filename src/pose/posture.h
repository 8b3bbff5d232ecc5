// Postures as data: src/pose/postures.txt (its header explains the format), compiled into the
// library. A posture is a list of rules on bones; pose.h applies them to a body's skeleton.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace mnk::pose {

enum class RuleKind { Aim, Keep, Rotate, Turn };

struct PostureRule {
  std::string bone;             // a single side (.X already expanded)
  RuleKind kind = RuleKind::Keep;
  std::string joint;            // Aim: the joint the bone's head aims at
  Eigen::Vector3d value = Eigen::Vector3d::Zero();  // Aim: direction (unit); Rotate: degrees; Turn: axis (unit)
  double degrees = 0;                               // Turn: the angle
};

struct Posture {
  std::string name;
  bool seat = false;  // seated: PosedBody::seat_height is the seat plane
  std::vector<PostureRule> rules;
};

// ParseError with the line for a malformed line, an unknown rule, a rule before its posture's
// declaration, a posture declared twice or a zero aim direction.
std::vector<Posture> parse_postures(std::string_view text, std::string_view name);

// The postures of src/pose/postures.txt, parsed once.
const std::vector<Posture>& builtin_postures();
// NotFoundError naming the posture and listing the known ones.
const Posture& find_posture(std::string_view name);

}  // namespace mnk::pose
