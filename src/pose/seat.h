// What a seat engineer reads off a seated manikin, defined on the body's skeleton (joint
// centres, as the SAE J826 H-point machine's links are): the H-point proxy (the hip-joint
// centre, the mid-point of the two hip joints: upperleg01.L/R heads), and the seated angles in
// degrees:
//   thigh: hip -> knee (lowerleg01 head) above horizontal (0 = thigh level, > 0 knees up);
//   knee:  the (3-D) interior angle at the knee between knee -> hip and knee -> ankle (foot head), 180 =
//          straight leg, 90 = shank square to the thigh;
//   trunk: hip-joint centre -> neck base (neck01 head) behind vertical (0 = upright, > 0 reclined).
// The thigh and trunk angles are of the segments' projections on the sagittal plane, so a
// rotation about the body's X axis changes them by exactly its angle.
#pragma once

#include <Eigen/Core>

#include "mesh/tri_mesh.h"
#include "skeleton/rig.h"

namespace mnk::pose {

struct SeatGeometry {
  Eigen::Vector3d h_point = Eigen::Vector3d::Zero();  // mm, the body's frame
  double thigh[2] = {0, 0};                           // left, right
  double knee[2] = {0, 0};
  double trunk = 0;
};

// From joint positions (#rig joints by 3, posed or at rest). NotFoundError when the rig lacks
// one of the bones named above.
SeatGeometry seat_geometry(const skeleton::Rig& rig, const MatrixX3d& joints);

// The H-point alone (the mid-point of the hip joints).
Eigen::Vector3d h_point(const skeleton::Rig& rig, const MatrixX3d& joints);

}  // namespace mnk::pose
