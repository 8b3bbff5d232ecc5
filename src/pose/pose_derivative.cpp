#include "pose/pose_derivative.h"

#include <Eigen/LU>
#include <algorithm>

#include "core/error.h"

namespace mnk::pose {

PoseDerivative::PoseDerivative(const Poser& poser, PosedBody posed, Skinning skinning)
    : poser_(poser), posed_(std::move(posed)), blend_(poser.body_rig().weights, posed_.bone_motions, skinning) {
  const std::size_t bones = poser.rig().bones.size();
  if (posed_.bone_motions.size() != bones ||
      posed_.vertex_transforms.size() != static_cast<std::size_t>(poser.regressor().vertex_count()))
    throw InvalidInputError("pose derivative: the posed body does not match the poser's rig");
  if (!posed_.floor_kept && !posed_.shift.isZero(0))
    throw InvalidInputError("pose derivative: a body placed at an H-point has no derivative here");
}

namespace {

// mm: the forward difference's step in a joint coordinate. The aims' rotations are smooth in the
// joints (the shortest turn onto a fixed direction), so the truncation error is ~ step / bone
// length (1e-6 relative); rounding is ~1e-13 mm in the differences of mm-sized positions.
constexpr double kAimStep = 1e-3;

double largest_rotation_difference(const std::vector<Eigen::Isometry3d>& a, const std::vector<Eigen::Isometry3d>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i].linear() - b[i].linear()).cwiseAbs().maxCoeff());
  return d;
}

}  // namespace

PoseDerivative::PoseDerivative(const Poser& poser, PosedBody posed, Skinning skinning, const Posture& posture)
    : PoseDerivative(poser, std::move(posed), skinning) {
  const skeleton::Rig& rig = poser.rig();
  const auto reference = poser.bone_motions(posed_.rest, posture, {});
  if (largest_rotation_difference(reference, posed_.bone_motions) > 1e-9)
    throw InvalidInputError("pose derivative: the body was not posed by posture '" + posture.name +
                            "' alone (explicit rotations or seat angles)");
  std::vector<int> joints;
  for (const auto& r : posture.rules) {
    // A rotate rule turns a bone in its own frame, which its joints' planes set: that part of
    // the derivative is not taken (no built-in posture has one).
    if (r.kind == RuleKind::Rotate)
      throw InvalidInputError("pose derivative: posture '" + posture.name + "' rotates bone '" + r.bone +
                              "' in its frame; only aim, keep and turn rules are differentiated");
    if (r.kind == RuleKind::Aim)
      for (int j : {rig.bones[static_cast<std::size_t>(rig.bone(r.bone))].head, rig.joint(r.joint)})
        if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
  }
  bone_moved_.assign(rig.bones.size(), 0);
  for (int j : joints)
    for (int axis = 0; axis < 3; ++axis) {
      BodySkeleton moved = posed_.rest;
      moved.joints(j, axis) += kAimStep;
      std::vector<Eigen::Matrix3d> D;
      for (const auto& T : poser.bone_motions(moved, posture, {})) D.push_back(T.linear());
      // The turned rotations on the body's own joints: only the rotations' part moves. A bone
      // moves when it turns or when a turned bone above it carries it (a kept foot below an
      // aimed shank).
      auto motions = place_bones(rig, posed_.rest, D);
      for (std::size_t b = 0; b < motions.size(); ++b) {
        motions[b].pretranslate(posed_.shift);
        if ((motions[b].matrix() - posed_.bone_motions[b].matrix()).cwiseAbs().maxCoeff() > 0) bone_moved_[b] = 1;
      }
      aims_.push_back({j, axis, VertexBlend(poser.body_rig().weights, motions, skinning)});
    }
}

void PoseDerivative::aim_differences(int32_t v, std::vector<Eigen::Vector3d>& out) const {
  const skeleton::SkinWeights& w = poser_.body_rig().weights;
  bool moved = false;
  for (const auto* i = w.begin(static_cast<std::size_t>(v)); i != w.end(static_cast<std::size_t>(v)) && !moved; ++i)
    moved = bone_moved_[static_cast<std::size_t>(i->bone)] != 0;
  if (!moved) {
    out.assign(aims_.size(), Eigen::Vector3d::Zero());
    return;
  }
  // The rest vertex from its posed position and transform.
  const auto& M = posed_.vertex_transforms[static_cast<std::size_t>(v)];
  const Eigen::Vector3d P = posed_.V.row(v).transpose();
  const Eigen::Vector3d x = M.leftCols<3>().partialPivLu().solve(P - M.col(3));
  out.clear();
  for (const auto& a : aims_) {
    const Affine34 T = a.blend.at(static_cast<std::size_t>(v));
    out.push_back((T.leftCols<3>() * x + T.col(3) - P) / kAimStep);
  }
}

void PoseDerivative::pull_back(const std::vector<int32_t>& vertex, const std::vector<Eigen::Vector3d>& d,
                               std::vector<int32_t>& rest_vertex, std::vector<Eigen::Vector3d>& rest_d) const {
  const skeleton::Rig& rig = poser_.rig();
  const std::size_t nb = rig.bones.size();
  std::vector<Eigen::Vector3d> bone_t(nb, Eigen::Vector3d::Zero());  // d value / d bone translation
  std::vector<Eigen::Vector3d> joint(rig.joints.size(), Eigen::Vector3d::Zero());  // d value / d rest joint
  std::vector<Eigen::Vector3d> turn;  // the rotations' part of one vertex
  const auto posed_term = [&](int32_t v, const Eigen::Vector3d& g) {
    const auto& M = posed_.vertex_transforms[static_cast<std::size_t>(v)];
    rest_vertex.push_back(v);
    rest_d.push_back(M.leftCols<3>().transpose() * g);
    blend_.add_transposed(static_cast<std::size_t>(v), g, bone_t);
    if (aims_.empty()) return;
    aim_differences(v, turn);
    for (std::size_t k = 0; k < aims_.size(); ++k)
      joint[static_cast<std::size_t>(aims_[k].joint)][aims_[k].axis] += turn[k].dot(g);
  };
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < vertex.size(); ++i) {
    posed_term(vertex[i], d[i]);
    shift += d[i];
  }
  // keep_floor: every posed vertex moves by shift.y = rest floor - posed floor (before the
  // shift), each floor the mean of its tied lowest vertices.
  if (posed_.floor_kept && shift.y() != 0) {
    const double up = shift.y() / static_cast<double>(posed_.floor_rest_vertices.size());
    for (int32_t v : posed_.floor_rest_vertices) rest_vertex.push_back(v), rest_d.push_back(Eigen::Vector3d(0, up, 0));
    const double down = -shift.y() / static_cast<double>(posed_.floor_posed_vertices.size());
    for (int32_t v : posed_.floor_posed_vertices) posed_term(v, Eigen::Vector3d(0, down, 0));
  }
  // Down the bone chain, children first: t_b = posed_head_b - D_b h_b and
  // posed_head_b = D_p (h_b - h_p) + posed_head_p (the root's: h_root).
  std::vector<Eigen::Vector3d> head = bone_t;  // d value / d posed_head_b, complete once b's children are done
  for (std::size_t b = nb; b-- > 0;) {
    const Eigen::Matrix3d& Db = posed_.bone_motions[b].linear();
    const auto h = static_cast<std::size_t>(rig.bones[b].head);
    joint[h] -= Db.transpose() * bone_t[b];
    const int p = rig.bones[b].parent;
    if (p < 0) {
      joint[h] += head[b];
      continue;
    }
    const Eigen::Vector3d carried = posed_.bone_motions[static_cast<std::size_t>(p)].linear().transpose() * head[b];
    joint[h] += carried;
    joint[static_cast<std::size_t>(rig.bones[static_cast<std::size_t>(p)].head)] -= carried;
    head[static_cast<std::size_t>(p)] += head[b];
  }
  // The joints are fixed combinations of rest vertices.
  const auto& R = poser_.regressor().matrix();
  for (Eigen::Index j = 0; j < R.outerSize(); ++j) {
    if (joint[static_cast<std::size_t>(j)].isZero(0)) continue;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(R, j); it; ++it) {
      rest_vertex.push_back(static_cast<int32_t>(it.col()));
      rest_d.push_back(it.value() * joint[static_cast<std::size_t>(j)]);
    }
  }
}

}  // namespace mnk::pose
