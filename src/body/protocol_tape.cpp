#include "body/protocol_tape.h"

#include <string>

#include "body/joint_points.h"
#include "core/error.h"
#include "pose/pose.h"

namespace mnk::body {

measure::PartLabels part_labels(const skeleton::BodyPartMap& parts) {
  measure::PartLabels out;
  for (int p = 0; p < skeleton::kBodyPartCount; ++p)
    out.names.emplace_back(skeleton::body_part_name(static_cast<skeleton::BodyPart>(p)));
  out.vertex_part.reserve(parts.vertex_part.size());
  for (const auto part : parts.vertex_part) out.vertex_part.push_back(static_cast<int8_t>(part));
  return out;
}

namespace {

// The rig's poser as the tape's: the body's skeleton regressed once, then each posture's bone
// motions, dual-quaternion skinning and the floor kept (pose::PoseOptions defaults).
class RigPoser final : public measure::MeshPoser {
 public:
  explicit RigPoser(const skeleton::BodyRig& rig)
      : poser_(rig, skeleton::JointRegressor(rig.rig,
                                             skeleton::parse_regressor_table(skeleton::builtin_regressor_text(),
                                                                             "src/skeleton/joint_regressor.txt"),
                                             skeleton::kRigBodyVertices)) {}

  void check_posture(const std::string& posture) const override { pose::find_posture(posture); }

  std::vector<measure::PosedMesh> pose(const MatrixX3d& V, const std::vector<std::string>& postures) const override {
    const pose::BodySkeleton rest = poser_.skeleton(V);
    std::vector<measure::PosedMesh> out;
    out.reserve(postures.size());
    for (const auto& name : postures) {
      pose::PosedBody b = poser_.pose(V, rest, pose::find_posture(name));
      out.push_back({std::move(b.V), b.seat_height});
    }
    return out;
  }

 private:
  pose::Poser poser_;
};

}  // namespace

std::shared_ptr<const measure::MeshPoser> protocol_poser(const skeleton::BodyRig& rig) {
  return std::make_shared<const RigPoser>(rig);
}

measure::Tape protocol_tape(const Template& t, const skeleton::BodyRig& rig, measure::DensityModel density) {
  if (static_cast<Eigen::Index>(rig.parts.vertex_part.size()) != t.mesh.V.rows())
    throw InvalidInputError("the rig labels " + std::to_string(rig.parts.vertex_part.size()) +
                            " vertices, the template has " + std::to_string(t.mesh.V.rows()));
  return measure::Tape(t.mesh.F, t.mesh.V.rows(), protocol_landmarks(t), measure::protocol_items(), density,
                       part_labels(rig.parts), protocol_poser(rig));
}

}  // namespace mnk::body
