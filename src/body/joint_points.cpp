#include "body/joint_points.h"

#include <algorithm>
#include <Eigen/Dense>

#include "core/error.h"

namespace mnk::body {

namespace {

const char* const kJoints[] = {"l-shoulder", "r-shoulder", "l-elbow", "r-elbow", "l-hand", "r-hand",
                               "l-upper-leg", "r-upper-leg", "l-knee", "r-knee", "l-ankle", "r-ankle",
                               "neck", "pelvis"};

measure::Landmark regress(const std::string& id, const std::string& group, const Eigen::Vector3d& c,
                          const MatrixX3d& V) {
  const Eigen::VectorXd d = (V.rowwise() - c.transpose()).rowwise().norm();
  const double near = d.minCoeff();
  std::vector<int32_t> ring;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (d[v] <= 1.6 * near) ring.push_back(static_cast<int32_t>(v));
  if (ring.size() < 4) throw MeshError(id + ": fewer than 4 body vertices around the joint");
  // A (4 x n) = [x; 1]; w = A^T (A A^T)^-1 [c; 1].
  Eigen::MatrixXd A(4, ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    A.block<3, 1>(0, i) = V.row(ring[i]).transpose();
    A(3, i) = 1.0;
  }
  Eigen::Vector4d rhs;
  rhs << c, 1.0;
  const Eigen::VectorXd w = A.transpose() * (A * A.transpose()).ldlt().solve(rhs);
  measure::Landmark l;
  l.id = id;
  for (std::size_t i = 0; i < ring.size(); ++i) l.weights.emplace_back(ring[i], w[i]);
  l.rule = "joint centre of base.obj group joint-" + group + " as min-norm affine combination of " +
           std::to_string(ring.size()) + " body vertices";
  return l;
}

const char* const kProtocolJoints[] = {"l-eye", "r-eye", "head", "spine-2", "l-finger-3-1", "r-finger-3-1"};

template <class Names>
std::vector<measure::Landmark> points_of(const Template& t, const Names& names) {
  std::vector<measure::Landmark> out;
  for (const char* name : names) {
    std::string id = std::string("joint_") + name;
    std::replace(id.begin(), id.end(), '-', '_');
    out.push_back(regress(id, name, find_joint(t, name).position, t.mesh.V));
  }
  return out;
}

}  // namespace

std::vector<measure::Landmark> joint_points(const Template& t) {
  return points_of(t, kJoints);
}

std::vector<measure::Landmark> protocol_joint_points(const Template& t) {
  return points_of(t, kProtocolJoints);
}

measure::LandmarkSet protocol_landmarks(const Template& t) {
  measure::LandmarkSet set = t.landmarks;
  for (auto& p : protocol_joint_points(t))
    if (set.find(p.id) < 0) set.add(std::move(p));
  return set;
}

const JointCentre& find_joint(const Template& t, const std::string& name) {
  for (const auto& j : t.joints)
    if (j.name == name) return j;
  throw NotFoundError("base.obj has no joint group 'joint-" + name + "'");
}

}  // namespace mnk::body
