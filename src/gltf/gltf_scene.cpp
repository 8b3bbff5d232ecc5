#include "gltf/gltf_scene.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace mnk::gltf {

MatrixX3d vertex_normals(const MatrixX3d& V, const MatrixX3i& F) {
  MatrixX3d N = MatrixX3d::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();  // length = 2 x area
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += n;
  }
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    const double len = N.row(v).norm();
    if (len > 0) N.row(v) /= len;
    else N.row(v) << 0, 1, 0;
  }
  return N;
}

void top_influences(const std::vector<std::vector<std::pair<int, double>>>& weights, int joint_count,
                    MatrixX4i& joints, MatrixX4d& top) {
  const auto n = static_cast<Eigen::Index>(weights.size());
  joints = MatrixX4i::Zero(n, 4);
  top = MatrixX4d::Zero(n, 4);
  for (Eigen::Index v = 0; v < n; ++v) {
    std::vector<std::pair<int, double>> list;  // one entry per joint (duplicates summed), w > 0
    for (const auto& [j, w] : weights[static_cast<std::size_t>(v)]) {
      if (j < 0 || j >= joint_count)
        throw InvalidInputError("vertex " + std::to_string(v) + ": joint " + std::to_string(j) + " out of [0, " +
                                std::to_string(joint_count) + ")");
      if (!(std::isfinite(w) && w >= 0))
        throw InvalidInputError("vertex " + std::to_string(v) + ": weight is negative or not finite");
      if (w == 0) continue;
      auto same = std::find_if(list.begin(), list.end(), [j = j](const auto& e) { return e.first == j; });
      if (same != list.end()) same->second += w;
      else list.emplace_back(j, w);
    }
    const std::size_t k = std::min<std::size_t>(kInfluencesPerVertex, list.size());
    std::partial_sort(list.begin(), list.begin() + k, list.end(),
                      [](const auto& a, const auto& b) { return a.second > b.second; });
    double sum = 0;
    for (std::size_t i = 0; i < k; ++i) sum += list[i].second;
    if (!(sum > 0)) throw InvalidInputError("vertex " + std::to_string(v) + " has no positive skin weight");
    for (std::size_t i = 0; i < k; ++i) {
      joints(v, static_cast<Eigen::Index>(i)) = list[i].first;
      top(v, static_cast<Eigen::Index>(i)) = list[i].second / sum;
    }
  }
}

void check_scene(const Scene& s) {
  if (s.V.rows() == 0 || s.F.rows() == 0) throw InvalidInputError("the scene has no mesh");
  if (!s.V.allFinite()) throw InvalidInputError("a vertex coordinate is not finite");
  if (s.F.minCoeff() < 0 || s.F.maxCoeff() >= s.V.rows()) throw InvalidInputError("a face index is out of range");
  if (s.normals.rows() != 0 && (s.normals.rows() != s.V.rows() || !s.normals.allFinite()))
    throw InvalidInputError("normals: " + std::to_string(s.normals.rows()) + " rows for " +
                            std::to_string(s.V.rows()) + " vertices, or not finite");
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const Joint& joint = s.joints[j];
    if (joint.parent < -1 || joint.parent >= static_cast<int>(j))
      throw InvalidInputError("joint '" + joint.name + "': parent " + std::to_string(joint.parent) +
                              " is not an earlier joint");
    if (!joint.position.allFinite() || !joint.rotation.coeffs().allFinite() ||
        std::abs(joint.rotation.norm() - 1) > 1e-6)
      throw InvalidInputError("joint '" + joint.name + "': position or rotation not finite or not unit");
  }
  if (!s.joints.empty()) {
    if (s.skin_joints.rows() != s.V.rows() || s.skin_weights.rows() != s.V.rows())
      throw InvalidInputError("skin: " + std::to_string(s.skin_joints.rows()) + " rows for " +
                              std::to_string(s.V.rows()) + " vertices");
    if (s.skin_joints.minCoeff() < 0 || s.skin_joints.maxCoeff() >= static_cast<int>(s.joints.size()))
      throw InvalidInputError("skin: a joint index is out of range");
    for (Eigen::Index v = 0; v < s.V.rows(); ++v)
      if (!s.skin_weights.row(v).allFinite() || s.skin_weights.row(v).minCoeff() < 0 || !(s.skin_weights.row(v).sum() > 0))
        throw InvalidInputError("skin: vertex " + std::to_string(v) + " has no positive finite weights");
  }
  for (const Landmark& l : s.landmarks)
    if (!l.position.allFinite()) throw InvalidInputError("landmark '" + l.name + "' is not finite");
}

}  // namespace mnk::gltf
