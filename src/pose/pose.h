// Posing a body in template topology: its skeleton from its own surface (joint regressor),
// bone rotations from a named posture (postures.txt) and/or explicit joint angles, then
// skinning. A Poser is immutable after construction: one instance can pose any number of
// bodies on any number of threads at once.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/tri_mesh.h"
#include "pose/body_skeleton.h"
#include "pose/posture.h"
#include "pose/skinning.h"
#include "skeleton/body_rig.h"
#include "skeleton/joint_regressor.h"

namespace mnk::pose {

// An explicit rotation of one bone, applied after the posture's rule for that bone: Euler
// angles in degrees, X then Y then Z about the bone's rest frame axes (Y along the bone, X the
// normal of its rotation plane: for a hinge such as the knee, rx is the flexion).
struct JointRotation {
  std::string bone;
  Eigen::Vector3d degrees = Eigen::Vector3d::Zero();
};

struct PoseOptions {
  Skinning skinning = Skinning::DualQuaternion;  // the measured choice: docs/skeleton.md
  // Move the posed body vertically so that its lowest vertex is as high as the rest body's (the
  // feet stay on the floor when the legs bend). Part of every bone's motion, so still linear.
  bool keep_floor = true;
};

struct PosedBody {
  MatrixX3d V;                                   // posed vertices, #13,380 by 3
  BodySkeleton rest;                             // the body's skeleton before posing
  MatrixX3d joints;                              // posed joint positions (#rig joints by 3)
  std::vector<Eigen::Isometry3d> bone_motions;   // per bone: rest -> posed rigid motion (world)
  std::vector<Affine34> vertex_transforms;       // per vertex: V_v = M_v [rest_v; 1]
  double floor_shift = 0;                        // the vertical move of keep_floor
  // Seated postures: the seat plane height, the lowest posed point of the trunk and thighs.
  double seat_height = std::numeric_limits<double>::quiet_NaN();
};

class Poser {
 public:
  // Reads the rig from shared_dir/data/makehuman-rig; the joint regressor is the built-in table.
  explicit Poser(const std::string& shared_dir);
  Poser(skeleton::BodyRig rig, skeleton::JointRegressor regressor);

  const skeleton::BodyRig& body_rig() const { return rig_; }
  const skeleton::Rig& rig() const { return rig_.rig; }
  const skeleton::JointRegressor& regressor() const { return regressor_; }

  // The skeleton of a rest body (#13,380 by 3, template topology, any units and placement).
  BodySkeleton skeleton(const MatrixX3d& rest_V) const { return body_skeleton(rig_.rig, regressor_, rest_V); }

  // Bone motions for a posture plus explicit rotations on a body's skeleton (no floor shift).
  // NotFoundError for an unknown bone or joint name.
  std::vector<Eigen::Isometry3d> bone_motions(const BodySkeleton& s, const Posture& posture,
                                              const std::vector<JointRotation>& rotations) const;

  // Poses a rest body. InvalidInputError when V is not #13,380 by 3 or not finite;
  // NotFoundError for an unknown posture, bone or joint.
  PosedBody pose(const MatrixX3d& rest_V, const Posture& posture, const std::vector<JointRotation>& rotations = {},
                 const PoseOptions& options = {}) const;
  PosedBody pose(const MatrixX3d& rest_V, std::string_view posture, const std::vector<JointRotation>& rotations = {},
                 const PoseOptions& options = {}) const;
  // The same with the body's skeleton already taken (skeleton(rest_V)): posing one body into
  // several postures regresses its joints once.
  PosedBody pose(const MatrixX3d& rest_V, const BodySkeleton& rest, const Posture& posture,
                 const std::vector<JointRotation>& rotations = {}, const PoseOptions& options = {}) const;

 private:
  skeleton::BodyRig rig_;
  skeleton::JointRegressor regressor_;
};

// The rest body back from a posed one (the inverse of each vertex's transform).
MatrixX3d unpose(const PosedBody& posed);

// Angle in degrees between two vectors (0..180), for checking postures.
double angle_degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace mnk::pose
