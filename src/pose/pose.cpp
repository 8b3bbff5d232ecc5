#include "pose/pose.h"

#include <cmath>

#include "core/error.h"
#include "pose/seat.h"

namespace mnk::pose {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Eigen::Matrix3d euler_xyz(const Eigen::Vector3d& degrees) {
  return (Eigen::AngleAxisd(degrees.x() * kDegree, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(degrees.y() * kDegree, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(degrees.z() * kDegree, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// Seat angles a body can take (degrees): beyond these the skinning folds the flesh.
constexpr double kThighRange[2] = {-45, 60}, kKneeRange[2] = {40, 180}, kTrunkRange[2] = {-30, 60};

void check_angle(double value, const double range[2], const char* what) {
  if (std::isnan(value)) return;
  if (!(value >= range[0] && value <= range[1]))
    throw InvalidInputError(std::string("the seated ") + what + " angle " + std::to_string(value) +
                            " is outside [" + std::to_string(range[0]) + ", " + std::to_string(range[1]) + "] degrees");
}

// The aim rule of `bone` in a posture (InvalidInputError when it has none).
PostureRule& aim_rule(Posture& p, const std::string& bone) {
  for (auto& r : p.rules)
    if (r.bone == bone && r.kind == RuleKind::Aim) return r;
  throw InvalidInputError("seat angles: posture '" + p.name + "' does not aim " + bone);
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

void Poser::check_rest_body(const MatrixX3d& rest_V) const {
  if (rest_V.rows() != regressor_.vertex_count())
    throw InvalidInputError("pose: the body has " + std::to_string(rest_V.rows()) + " vertices, expected " +
                            std::to_string(regressor_.vertex_count()) + " (template topology)");
  if (!rest_V.allFinite()) throw InvalidInputError("pose: the body has a non-finite coordinate");
}

Posture Poser::seated_posture(const BodySkeleton& s, const Posture& posture, const SeatAngles& a) const {
  if (!a.any()) return posture;
  if (!posture.seat)
    throw InvalidInputError("seat angles need a seated posture; '" + posture.name + "' is not one");
  check_angle(a.thigh, kThighRange, "thigh");
  check_angle(a.knee, kKneeRange, "knee");
  check_angle(a.trunk, kTrunkRange, "trunk");
  Posture p = posture;
  for (const char* side : {"L", "R"}) {
    PostureRule& thigh = aim_rule(p, std::string("upperleg01.") + side);
    PostureRule& shank = aim_rule(p, std::string("lowerleg01.") + side);
    // Directions in the sagittal plane at angle phi above the forward axis: (0, sin, cos).
    const double t = std::isnan(a.thigh) ? std::atan2(thigh.value.y(), thigh.value.z()) : a.thigh * kDegree;
    if (!std::isnan(a.thigh)) thigh.value = Eigen::Vector3d(0, std::sin(t), std::cos(t));
    // The shank points from the knee at thigh + 180 + knee degrees (knee 90: straight down for a level thigh).
    if (!std::isnan(a.knee)) shank.value = Eigen::Vector3d(0, -std::sin(t + a.knee * kDegree), -std::cos(t + a.knee * kDegree));
  }
  if (!std::isnan(a.trunk)) {
    std::string root;  // the rig's one root bone ("root")
    for (const auto& b : rig_.rig.bones)
      if (b.parent < 0) root = b.name;
    for (const auto& r : p.rules)
      if (r.bone == root) throw InvalidInputError("seat angles: posture '" + p.name + "' already turns the root bone");
    // A turn about +X tilts the trunk forward: by the rest angle minus the requested one.
    PostureRule turn;
    turn.bone = root;
    turn.kind = RuleKind::Turn;
    turn.value = Eigen::Vector3d::UnitX();
    turn.degrees = seat_geometry(rig_.rig, s.joints).trunk - a.trunk;
    p.rules.insert(p.rules.begin(), turn);
  }
  return p;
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
  for (std::size_t b = 0; b < n; ++b) {
    const int p = rig.bones[b].parent;
    const Eigen::Vector3d h = s.head(rig, static_cast<int>(b));
    const Eigen::Matrix3d Dp = p < 0 ? Eigen::Matrix3d::Identity() : D[p];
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
  }
  return place_bones(rig, s, D);
}

std::vector<Eigen::Isometry3d> place_bones(const skeleton::Rig& rig, const BodySkeleton& s,
                                           const std::vector<Eigen::Matrix3d>& D) {
  const std::size_t n = rig.bones.size();
  std::vector<Eigen::Vector3d> posed_head(n);
  std::vector<Eigen::Isometry3d> motion(n);
  for (std::size_t b = 0; b < n; ++b) {
    const int p = rig.bones[b].parent;
    const Eigen::Vector3d h = s.head(rig, static_cast<int>(b));
    posed_head[b] = p < 0 ? h : Eigen::Vector3d(D[p] * (h - s.head(rig, p)) + posed_head[p]);
    motion[b].linear() = D[b];
    motion[b].translation() = posed_head[b] - D[b] * h;
  }
  return motion;
}

PosedBody Poser::pose(const MatrixX3d& rest_V, const Posture& posture, const std::vector<JointRotation>& rotations,
                      const PoseOptions& options) const {
  check_rest_body(rest_V);
  return pose(rest_V, skeleton(rest_V), posture, rotations, options);
}

PosedBody Poser::pose(const MatrixX3d& rest_V, const BodySkeleton& rest, const Posture& posture,
                      const std::vector<JointRotation>& rotations, const PoseOptions& options) const {
  if (rest_V.rows() != regressor_.vertex_count() || rest.joints.rows() != static_cast<Eigen::Index>(rig_.rig.joints.size()))
    throw InvalidInputError("pose: the body has " + std::to_string(rest_V.rows()) + " vertices and " +
                            std::to_string(rest.joints.rows()) + " joints, expected " +
                            std::to_string(regressor_.vertex_count()) + " and " + std::to_string(rig_.rig.joints.size()));
  PosedBody out;
  out.posture = posture.name;
  out.rest = rest;
  out.bone_motions = bone_motions(out.rest, seated_posture(out.rest, posture, options.seat), rotations);
  finish_pose(rest_V, posture.seat, options, out);
  return out;
}

PosedBody Poser::pose_with_rotations_of(const MatrixX3d& rest_V, const PosedBody& like, const PoseOptions& options) const {
  check_rest_body(rest_V);
  if (like.bone_motions.size() != rig_.rig.bones.size())
    throw InvalidInputError("pose: the reference pose has " + std::to_string(like.bone_motions.size()) +
                            " bone motions, the rig " + std::to_string(rig_.rig.bones.size()) + " bones");
  PosedBody out;
  out.posture = like.posture;
  out.rest = skeleton(rest_V);
  std::vector<Eigen::Matrix3d> D;
  D.reserve(like.bone_motions.size());
  for (const auto& T : like.bone_motions) D.push_back(T.linear());
  out.bone_motions = place_bones(rig_.rig, out.rest, D);
  finish_pose(rest_V, !std::isnan(like.seat_height), options, out);
  return out;
}

namespace {

// The vertices within 1e-6 of the lowest value of column 1 among those `take` accepts.
template <class Take>
std::vector<int32_t> lowest_vertices(const MatrixX3d& V, Take take, double& lowest) {
  lowest = std::numeric_limits<double>::infinity();
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (take(v)) lowest = std::min(lowest, V(v, 1));
  std::vector<int32_t> out;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (take(v) && V(v, 1) <= lowest + 1e-6) out.push_back(static_cast<int32_t>(v));
  return out;
}

}  // namespace

void Poser::finish_pose(const MatrixX3d& rest_V, bool seated, const PoseOptions& options, PosedBody& out) const {
  out.vertex_transforms = blend_transforms(rig_.weights, out.bone_motions, options.skinning);
  out.V = apply_transforms(out.vertex_transforms, rest_V);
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
  // The placement: a translation, part of every bone's motion, so the body stays linear in rest.
  if (options.h_point) {
    if (!options.h_point->allFinite()) throw InvalidInputError("pose: the H-point placement is not finite");
    out.shift = *options.h_point - pose::h_point(rig, out.joints);
  } else if (options.keep_floor) {
    const auto every = [](Eigen::Index) { return true; };
    double rest_floor = 0, posed_floor = 0;
    out.floor_rest_vertices = lowest_vertices(rest_V, every, rest_floor);
    out.floor_posed_vertices = lowest_vertices(out.V, every, posed_floor);
    out.floor_kept = true;
    out.shift.y() = rest_floor - posed_floor;
  }
  out.V.rowwise() += out.shift.transpose();
  out.joints.rowwise() += out.shift.transpose();
  for (auto& M : out.vertex_transforms) M.col(3) += out.shift;
  for (auto& T : out.bone_motions) T.pretranslate(out.shift);
  if (seated) {
    const auto trunk_or_thigh = [&](Eigen::Index v) {
      const auto part = rig_.parts.vertex_part[static_cast<std::size_t>(v)];
      return part == skeleton::BodyPart::Torso || part == skeleton::BodyPart::ThighL || part == skeleton::BodyPart::ThighR;
    };
    out.seat_vertices = lowest_vertices(out.V, trunk_or_thigh, out.seat_height);
  }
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
