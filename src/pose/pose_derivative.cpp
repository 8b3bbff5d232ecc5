#include "pose/pose_derivative.h"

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

void PoseDerivative::pull_back(const std::vector<int32_t>& vertex, const std::vector<Eigen::Vector3d>& d,
                               std::vector<int32_t>& rest_vertex, std::vector<Eigen::Vector3d>& rest_d) const {
  const skeleton::Rig& rig = poser_.rig();
  const std::size_t nb = rig.bones.size();
  std::vector<Eigen::Vector3d> bone_t(nb, Eigen::Vector3d::Zero());  // d value / d bone translation
  const auto posed_term = [&](int32_t v, const Eigen::Vector3d& g) {
    const auto& M = posed_.vertex_transforms[static_cast<std::size_t>(v)];
    rest_vertex.push_back(v);
    rest_d.push_back(M.leftCols<3>().transpose() * g);
    blend_.add_transposed(static_cast<std::size_t>(v), g, bone_t);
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
  std::vector<Eigen::Vector3d> joint(rig.joints.size(), Eigen::Vector3d::Zero());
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
