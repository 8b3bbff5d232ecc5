#include "pose/body_skeleton.h"

#include <Eigen/Geometry>

#include "core/error.h"

namespace mnk::pose {

Eigen::Vector3d BodySkeleton::head(const skeleton::Rig& rig, int bone) const {
  return joints.row(rig.bones.at(static_cast<std::size_t>(bone)).head).transpose();
}
Eigen::Vector3d BodySkeleton::tail(const skeleton::Rig& rig, int bone) const {
  return joints.row(rig.bones.at(static_cast<std::size_t>(bone)).tail).transpose();
}

BodySkeleton body_skeleton(const skeleton::Rig& rig, const skeleton::JointRegressor& regressor, const MatrixX3d& V) {
  BodySkeleton s;
  s.joints = regressor.joints(V);
  for (std::size_t b = 0; b < rig.bones.size(); ++b) {
    const int bi = static_cast<int>(b);
    const Eigen::Vector3d along = s.tail(rig, bi) - s.head(rig, bi);
    if (!(along.norm() > 1e-9 * (1.0 + s.head(rig, bi).norm())))
      throw InvalidInputError("bone '" + rig.bones[b].name + "' has zero length on this body");
    const Eigen::Vector3d y = along.normalized();
    // Plane normal n = normalize(cross(normalize(p3 - p2), normalize(p2 - p1))), averaged over
    // the bone's planes (MakeHuman's skeleton.py convention).
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (const auto& p : rig.bones[b].planes) {
      const Eigen::Vector3d p1 = s.joints.row(p[0]).transpose(), p2 = s.joints.row(p[1]).transpose(),
                            p3 = s.joints.row(p[2]).transpose();
      const Eigen::Vector3d a = (p3 - p2).normalized(), c = (p2 - p1).normalized();
      const Eigen::Vector3d m = a.cross(c);
      if (m.norm() > 1e-12) n += m.normalized();
    }
    // A degenerate or missing plane: any normal perpendicular to the bone.
    if ((n - n.dot(y) * y).norm() < 1e-9) n = y.unitOrthogonal();
    const Eigen::Vector3d z = n.cross(y).normalized();
    const Eigen::Vector3d x = y.cross(z).normalized();
    Eigen::Matrix3d f;
    f << x, y, z;
    s.frames.push_back(f);
  }
  return s;
}

}  // namespace mnk::pose
