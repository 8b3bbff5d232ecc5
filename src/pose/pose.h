// Posing a body in template topology: its skeleton from its own surface (joint regressor),
// bone rotations from a named posture (postures.txt) and/or explicit joint angles, then
// skinning. A Poser is immutable after construction: one instance can pose any number of
// bodies on any number of threads at once.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>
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

// Seated postures' angles (seat.h defines them on the skeleton), degrees; NaN keeps the
// posture's own. The thigh and knee replace the posture's aim of upperleg01 and lowerleg01 (both
// sides); the trunk turns the root bone about the body's X axis (the legs keep their aims).
struct SeatAngles {
  double thigh = std::numeric_limits<double>::quiet_NaN();  // hip->knee above horizontal
  double knee = std::numeric_limits<double>::quiet_NaN();   // interior knee angle (180 = straight)
  double trunk = std::numeric_limits<double>::quiet_NaN();  // hip centre->neck behind vertical
  bool any() const { return !std::isnan(thigh) || !std::isnan(knee) || !std::isnan(trunk); }
};

struct PoseOptions {
  Skinning skinning = Skinning::DualQuaternion;  // the measured choice: docs/skeleton.md
  // Move the posed body vertically so that its lowest vertex is as high as the rest body's (the
  // feet stay on the floor when the legs bend). Part of every bone's motion, so still linear.
  bool keep_floor = true;
  SeatAngles seat;  // seated postures only (InvalidInputError for another posture)
  // Translate the posed body so that its H-point (seat.h: the hip-joint centre) lands here,
  // instead of keep_floor's vertical move.
  std::optional<Eigen::Vector3d> h_point;
};

struct PosedBody {
  MatrixX3d V;                                   // posed vertices, #13,380 by 3
  BodySkeleton rest;                             // the body's skeleton before posing
  MatrixX3d joints;                              // posed joint positions (#rig joints by 3)
  std::vector<Eigen::Isometry3d> bone_motions;   // per bone: rest -> posed rigid motion (world)
  std::vector<Affine34> vertex_transforms;       // per vertex: V_v = M_v [rest_v; 1]
  std::string posture;                           // the posture's name
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // the move of keep_floor or h_point placement
  // Seated postures: the seat plane height, the lowest posed point of the trunk and thighs.
  double seat_height = std::numeric_limits<double>::quiet_NaN();
  // The vertices that set the placement and the seat (several when tied within 1e-6, as mirror
  // pairs are), for the posing's derivative (pose_derivative.h): keep_floor's lowest rest and
  // lowest posed vertex (before the shift), and the seat's lowest vertex.
  std::vector<int32_t> floor_rest_vertices, floor_posed_vertices, seat_vertices;
  bool floor_kept = false;  // keep_floor placed the body (not h_point, not unplaced)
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

  // The posture with the seat angles applied on this skeleton (the posture itself when none is
  // given). InvalidInputError for seat angles on a posture that is not seated, out of range, or
  // on a posture without the aims they replace.
  Posture seated_posture(const BodySkeleton& s, const Posture& posture, const SeatAngles& angles) const;

  // Bone motions for a posture plus explicit rotations on a body's skeleton (no floor shift).
  // NotFoundError for an unknown bone or joint name.
  std::vector<Eigen::Isometry3d> bone_motions(const BodySkeleton& s, const Posture& posture,
                                              const std::vector<JointRotation>& rotations) const;

  // The same bone rotations on another rest body: each bone keeps `like`'s rotation and follows
  // this body's joints (the map whose derivative pose_derivative.h takes), then skinning and
  // the placement of `options`. InvalidInputError as pose().
  PosedBody pose_with_rotations_of(const MatrixX3d& rest_V, const PosedBody& like, const PoseOptions& options = {}) const;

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
  // InvalidInputError when rest_V is not #vertex_count() by 3 or not finite.
  void check_rest_body(const MatrixX3d& rest_V) const;
  // Skinning, posed joints, placement and seat of a body whose bone motions are set.
  void finish_pose(const MatrixX3d& rest_V, bool seated, const PoseOptions& options, PosedBody& out) const;

  skeleton::BodyRig rig_;
  skeleton::JointRegressor regressor_;
};

// Each bone's rest -> posed rigid motion from its rotation D[b] (world frame): a bone's head
// stays on its parent as the parent carries it, the root's head stays in place.
std::vector<Eigen::Isometry3d> place_bones(const skeleton::Rig& rig, const BodySkeleton& s,
                                           const std::vector<Eigen::Matrix3d>& D);

// The rest body back from a posed one (the inverse of each vertex's transform).
MatrixX3d unpose(const PosedBody& posed);

// Angle in degrees between two vectors (0..180), for checking postures.
double angle_degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace mnk::pose
