#include "pose/seat.h"

#include <cmath>

namespace mnk::pose {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Eigen::Vector3d at(const skeleton::Rig& rig, const MatrixX3d& J, const std::string& joint) {
  return J.row(rig.joint(joint)).transpose();
}

}  // namespace

Eigen::Vector3d h_point(const skeleton::Rig& rig, const MatrixX3d& joints) {
  return 0.5 * (at(rig, joints, "upperleg01.L____head") + at(rig, joints, "upperleg01.R____head"));
}

SeatGeometry seat_geometry(const skeleton::Rig& rig, const MatrixX3d& joints) {
  SeatGeometry g;
  g.h_point = h_point(rig, joints);
  const char* sides[2] = {"L", "R"};
  for (int s = 0; s < 2; ++s) {
    const std::string side = sides[s];
    const Eigen::Vector3d hip = at(rig, joints, "upperleg01." + side + "____head");
    const Eigen::Vector3d knee = at(rig, joints, "lowerleg01." + side + "____head");
    const Eigen::Vector3d ankle = at(rig, joints, "foot." + side + "____head");
    const Eigen::Vector3d thigh = knee - hip;
    g.thigh[s] = std::atan2(thigh.y(), thigh.z()) / kDegree;
    const Eigen::Vector3d up = hip - knee, down = ankle - knee;
    g.knee[s] = std::atan2(up.cross(down).norm(), up.dot(down)) / kDegree;
  }
  const Eigen::Vector3d trunk = at(rig, joints, "neck01____head") - g.h_point;
  g.trunk = std::atan2(-trunk.z(), trunk.y()) / kDegree;
  return g;
}

}  // namespace mnk::pose
