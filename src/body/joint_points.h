// Joint centres as virtual landmarks: a joint cube of base.obj is helper geometry that a body
// made only of the 13,380 body vertices does not have, so each joint centre is re-expressed as
// a fixed affine combination of the body vertices around it. The weights are the minimum-norm
// solution of sum w_i x_i = c, sum w_i = 1 over the body vertices closer to c than 1.6 times
// the nearest one's distance: exact on the template, and it moves with the surrounding flesh.
#pragma once

#include <vector>

#include "body/template.h"

namespace mnk::body {

// The joint points the measurements use, named "joint_<name>" with '-' turned into '_'
// (joint_l_shoulder, joint_l_elbow, joint_l_hand, ... and their right-hand mirrors).
std::vector<measure::Landmark> joint_points(const Template& t);

// The further joint points of the protocol table (measure::protocol_items): the eyes, the head,
// the spine-2 joint (the lower thorax) and the middle fingers' knuckles.
std::vector<measure::Landmark> protocol_joint_points(const Template& t);

// The template's landmarks plus protocol_joint_points: what a tape of the protocol table needs.
measure::LandmarkSet protocol_landmarks(const Template& t);

// The joint centre `name` (e.g. "l-elbow"); NotFoundError when base.obj has no such group.
const JointCentre& find_joint(const Template& t, const std::string& name);

}  // namespace mnk::body
