// A body's own skeleton: the rig's joints placed by the joint regressor on the body's surface,
// and each bone's rest frame (MakeHuman's convention: Y from head to tail, X the normal of the
// bone's rotation plane, Z = X x Y).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mesh/tri_mesh.h"
#include "skeleton/joint_regressor.h"
#include "skeleton/rig.h"

namespace mnk::pose {

struct BodySkeleton {
  MatrixX3d joints;                     // #rig joints by 3, the body's frame and units
  std::vector<Eigen::Matrix3d> frames;  // per bone: columns X, Y, Z (orthonormal, right-handed)
  Eigen::Vector3d head(const skeleton::Rig& rig, int bone) const;
  Eigen::Vector3d tail(const skeleton::Rig& rig, int bone) const;
};

// V #regressor.vertex_count() by 3. InvalidInputError for another vertex count or a bone of zero
// length on this body (its joints coincide).
BodySkeleton body_skeleton(const skeleton::Rig& rig, const skeleton::JointRegressor& regressor, const MatrixX3d& V);

}  // namespace mnk::pose
