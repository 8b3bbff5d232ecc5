#include "pose/pose.h"

#include <cmath>

#include "core/error.h"

namespace mnk::pose {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Eigen::Matrix3d euler_xyz(const Eigen::Vector3d& degrees) {
  return (Eigen::AngleAxisd(degrees.x() * kDegree, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(degrees.y() * kDegree, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(degrees.z() * kDegree, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

}  // namespace

Poser::Poser(const std::string& shared_dir)
    : Poser(skeleton::load_body_rig(shared_dir),
            skeleton::JointRegressor(skeleton::read_rig(skeleton::default_rig_path(shared_dir), skeleton::kRigVertexLimit),
                                     skeleton::parse_regressor_table(skeleton::builtin_regressor_text(),
                                                                     "src/skeleton/joint_regressor.txt"),
                                     skeleton::kRigBodyVertices)) {}

Poser::Poser(skeleton::BodyRig rig, skeleton::JointRegressor regressor)
    : rig_(std::move(rig)), regressor_(std::move(regressor)) {
  if (regressor_.joint_count() != rig_.rig.joints.size() ||
      regressor_.vertex_count() != static_cast<int64_t>(rig_.weights.vertex_count()))
    throw InvalidInputError("Poser: the joint regressor does not match the rig");
}

std::vector<Eigen::Isometry3d> Poser::bone_motions(const BodySkeleton& s, const Posture& posture,
                                                   const std::vector<JointRotation>& rotations) const {
  const skeleton::Rig& rig = rig_.rig;
  const std::size_t n = rig.bones.size();
  // Rules and rotations by bone (names resolved first, so a typo fails before any work).
  std::vector<const PostureRule*> rule(n, nullptr);
  std::vector<int> aim_joint(n, -1);
  for (const auto& r : posture.rules) {
    const int b = rig.bone(r.bone);
    rule[b] = &r;
    if (r.kind == RuleKind::Aim) aim_joint[b] = rig.joint(r.joint);
  }
  std::vector<Eigen::Matrix3d> extra(n, Eigen::Matrix3d::Identity());
  for (const auto& r : rotations) {
    if (!r.degrees.allFinite()) throw InvalidInputError("rotation of bone '" + r.bone + "' is not finite");
    const int b = rig.bone(r.bone);
    extra[b] = extra[b] * s.frames[b] * euler_xyz(r.degrees) * s.frames[b].transpose();
  }

  std::vector<Eigen::Matrix3d> D(n);
  std::vector<Eigen::Vector3d> posed_head(n);
  std::vector<Eigen::Isometry3d> motion(n);
  for (std::size_t b = 0; b < n; ++b) {
    const int p = rig.bones[b].parent;
    const Eigen::Vector3d h = s.head(rig, static_cast<int>(b));
    const Eigen::Matrix3d Dp = p < 0 ? Eigen::Matrix3d::Identity() : D[p];
    posed_head[b] = p < 0 ? h : Eigen::Vector3d(D[p] * (h - s.head(rig, p)) + posed_head[p]);
    Eigen::Matrix3d Db = Dp;
    if (const PostureRule* r = rule[b]) {
      switch (r->kind) {
        case RuleKind::Aim: {
          const Eigen::Vector3d u = Dp * (s.joints.row(aim_joint[b]).transpose() - h);
          Db = Eigen::Quaterniond::FromTwoVectors(u, r->value).toRotationMatrix() * Dp;
          break;
        }
        case RuleKind::Keep: Db = Eigen::Matrix3d::Identity(); break;
        case RuleKind::Rotate: Db = Dp * s.frames[b] * euler_xyz(r->value) * s.frames[b].transpose(); break;
        case RuleKind::Turn: Db = Eigen::AngleAxisd(r->degrees * kDegree, r->value).toRotationMatrix() * Dp; break;
      }
    }
    D[b] = Db * extra[b];
    motion[b].linear() = D[b];
    motion[b].translation() = posed_head[b] - D[b] * h;
  }
  return motion;
}

PosedBody Poser::pose(const MatrixX3d& rest_V, const Posture& posture, const std::vector<JointRotation>& rotations,
                      const PoseOptions& options) const {
  if (rest_V.rows() != regressor_.vertex_count())
    throw InvalidInputError("pose: the body has " + std::to_string(rest_V.rows()) + " vertices, expected " +
                            std::to_string(regressor_.vertex_count()) + " (template topology)");
  if (!rest_V.allFinite()) throw InvalidInputError("pose: the body has a non-finite coordinate");
  return pose(rest_V, skeleton(rest_V), posture, rotations, options);
}

PosedBody Poser::pose(const MatrixX3d& rest_V, const BodySkeleton& rest, const Posture& posture,
                      const std::vector<JointRotation>& rotations, const PoseOptions& options) const {
  if (rest_V.rows() != regressor_.vertex_count() || rest.joints.rows() != static_cast<Eigen::Index>(rig_.rig.joints.size()))
    throw InvalidInputError("pose: the body has " + std::to_string(rest_V.rows()) + " vertices and " +
                            std::to_string(rest.joints.rows()) + " joints, expected " +
                            std::to_string(regressor_.vertex_count()) + " and " + std::to_string(rig_.rig.joints.size()));
  PosedBody out;
  out.rest = rest;
  out.bone_motions = bone_motions(out.rest, posture, rotations);
  out.vertex_transforms = blend_transforms(rig_.weights, out.bone_motions, options.skinning);
  out.V = apply_transforms(out.vertex_transforms, rest_V);
  if (options.keep_floor) {
    out.floor_shift = rest_V.col(1).minCoeff() - out.V.col(1).minCoeff();
    out.V.col(1).array() += out.floor_shift;
    for (auto& M : out.vertex_transforms) M(1, 3) += out.floor_shift;
    for (auto& T : out.bone_motions) T.translation().y() += out.floor_shift;
  }
  // Posed joints: a bone's tail moves with the bone, its head with the bone too (the same point
  // as the parent carries it).
  const skeleton::Rig& rig = rig_.rig;
  out.joints = out.rest.joints;
  std::vector<char> done(rig.joints.size(), 0);
  for (std::size_t b = 0; b < rig.bones.size(); ++b)
    for (int j : {rig.bones[b].tail, rig.bones[b].head})
      if (!done[j]) {
        out.joints.row(j) = (out.bone_motions[b] * out.rest.joints.row(j).transpose()).transpose();
        done[j] = 1;
      }
  if (posture.seat) {
    double seat = std::numeric_limits<double>::infinity();
    for (Eigen::Index v = 0; v < out.V.rows(); ++v) {
      const auto part = rig_.parts.vertex_part[static_cast<std::size_t>(v)];
      if (part == skeleton::BodyPart::Torso || part == skeleton::BodyPart::ThighL || part == skeleton::BodyPart::ThighR)
        seat = std::min(seat, out.V(v, 1));
    }
    out.seat_height = seat;
  }
  return out;
}

PosedBody Poser::pose(const MatrixX3d& rest_V, std::string_view posture, const std::vector<JointRotation>& rotations,
                      const PoseOptions& options) const {
  return pose(rest_V, find_posture(posture), rotations, options);
}

MatrixX3d unpose(const PosedBody& posed) { return apply_inverse_transforms(posed.vertex_transforms, posed.V); }

double angle_degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) / kDegree;
}

}  // namespace mnk::pose
