#include "body/protocol_tape.h"

#include <map>
#include <string>

#include "body/joint_points.h"
#include "core/error.h"
#include "pose/pose.h"
#include "pose/pose_derivative.h"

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


// pose/pose_derivative.h as the tape's PoseGradient: with the posture, the aims' rotations
// included; without (the rotations held on a reference's), exact for the held map.
class Gradient final : public measure::PoseGradient {
 public:
  Gradient(const pose::Poser& poser, pose::PosedBody posed, const pose::Posture* posture)
      : derivative_(posture ? pose::PoseDerivative(poser, std::move(posed), pose::PoseOptions{}.skinning, *posture)
                            : pose::PoseDerivative(poser, std::move(posed), pose::PoseOptions{}.skinning)) {}
  void pull_back(measure::VertexGradient& g) const override {
    measure::VertexGradient rest;
    std::vector<int32_t> vertex;
    std::vector<Eigen::Vector3d> d;
    derivative_.pull_back(g.vertices(), g.derivatives(), vertex, d);
    for (std::size_t i = 0; i < vertex.size(); ++i) rest.add(vertex[i], d[i]);
    g = std::move(rest);
  }

 private:
  pose::PoseDerivative derivative_;
};

// The rig's poser as the tape's: the body's skeleton regressed once, then each posture's bone
// motions, dual-quaternion skinning and the floor kept (pose::PoseOptions defaults). With a
// reference body, each posture's bone rotations are those it takes on the reference.
class RigPoser final : public measure::MeshPoser {
 public:
  explicit RigPoser(const skeleton::BodyRig& rig, const MatrixX3d* reference = nullptr)
      : poser_(rig, skeleton::JointRegressor(rig.rig,
                                             skeleton::parse_regressor_table(skeleton::builtin_regressor_text(),
                                                                             "src/skeleton/joint_regressor.txt"),
                                             skeleton::kRigBodyVertices)) {
    if (reference)
      for (const auto& posture : pose::builtin_postures()) reference_poses_.emplace(posture.name, poser_.pose(*reference, posture));
  }

  void check_posture(const std::string& posture) const override { pose::find_posture(posture); }

  std::vector<measure::PosedMesh> pose(const MatrixX3d& V, const std::vector<std::string>& postures,
                                       bool derivatives) const override {
    const pose::BodySkeleton rest = poser_.skeleton(V);
    std::vector<measure::PosedMesh> out;
    out.reserve(postures.size());
    for (const auto& name : postures) {
      pose::PosedBody b = reference_poses_.empty() ? poser_.pose(V, rest, pose::find_posture(name))
                                                   : poser_.pose_with_rotations_of(V, reference_poses_.at(name));
      measure::PosedMesh m;
      m.seat_height = b.seat_height + kAnsurSeatCompression;
      m.seat_vertices = b.seat_vertices;
      if (derivatives) {
        m.V = b.V;
        m.gradient = std::make_shared<const Gradient>(
            poser_, std::move(b), reference_poses_.empty() ? &pose::find_posture(name) : nullptr);
      } else {
        m.V = std::move(b.V);
      }
      out.push_back(std::move(m));
    }
    return out;
  }

 private:
  pose::Poser poser_;
  // Each posture posed on the reference body, whose rotations every body then takes; empty:
  // each body's own rotations.
  std::map<std::string, pose::PosedBody> reference_poses_;
};

}  // namespace

std::shared_ptr<const measure::MeshPoser> protocol_poser(const skeleton::BodyRig& rig) {
  return std::make_shared<const RigPoser>(rig);
}

std::shared_ptr<const measure::MeshPoser> protocol_poser_with_rotations_of(const skeleton::BodyRig& rig,
                                                                           const MatrixX3d& reference) {
  return std::make_shared<const RigPoser>(rig, &reference);
}

measure::Tape protocol_tape(const Template& t, const skeleton::BodyRig& rig, measure::DensityModel density,
                            std::shared_ptr<const measure::MeshPoser> poser) {
  if (static_cast<Eigen::Index>(rig.parts.vertex_part.size()) != t.mesh.V.rows())
    throw InvalidInputError("the rig labels " + std::to_string(rig.parts.vertex_part.size()) +
                            " vertices, the template has " + std::to_string(t.mesh.V.rows()));
  return measure::Tape(t.mesh.F, t.mesh.V.rows(), protocol_landmarks(t), measure::protocol_items(), density,
                       part_labels(rig.parts), poser ? std::move(poser) : protocol_poser(rig));
}

}  // namespace mnk::body
