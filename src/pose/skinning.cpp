#include "pose/skinning.h"

#include <Eigen/LU>
#include <cmath>

#include "core/error.h"

namespace mnk::pose {
namespace {

struct DualQuaternion {
  Eigen::Quaterniond real, dual;
};

DualQuaternion to_dual(const Eigen::Isometry3d& T) {
  DualQuaternion d;
  d.real = Eigen::Quaterniond(T.rotation());
  const Eigen::Vector3d t = T.translation();
  const Eigen::Quaterniond tq(0, t.x(), t.y(), t.z());
  d.dual.coeffs() = 0.5 * (tq * d.real).coeffs();
  return d;
}

}  // namespace

VertexBlend::VertexBlend(const skeleton::SkinWeights& weights, const std::vector<Eigen::Isometry3d>& bones,
                         Skinning method)
    : weights_(&weights), method_(method) {
  if (method == Skinning::LinearBlend) {
    matrices_.reserve(bones.size());
    for (const auto& T : bones) matrices_.push_back(T.matrix().topRows<3>());
    return;
  }
  real_.reserve(bones.size());
  dual_.reserve(bones.size());
  for (const auto& T : bones) {
    const DualQuaternion d = to_dual(T);
    real_.push_back(d.real.coeffs());
    dual_.push_back(d.dual.coeffs());
  }
}

Affine34 VertexBlend::at(std::size_t v) const {
  const skeleton::SkinWeights& w = *weights_;
  if (method_ == Skinning::LinearBlend) {
    Affine34 m = Affine34::Zero();
    for (const auto* i = w.begin(v); i != w.end(v); ++i) m += i->weight * matrices_[static_cast<std::size_t>(i->bone)];
    return m;
  }
  const Eigen::Vector4d& pivot = real_[static_cast<std::size_t>(w.begin(v)->bone)];
  Eigen::Vector4d real = Eigen::Vector4d::Zero(), dual = Eigen::Vector4d::Zero();
  for (const auto* i = w.begin(v); i != w.end(v); ++i) {
    const auto b = static_cast<std::size_t>(i->bone);
    // q and -q are the same rotation: take the one on the pivot's side.
    const double s = real_[b].dot(pivot) < 0 ? -i->weight : i->weight;
    real += s * real_[b];
    dual += s * dual_[b];
  }
  const double norm = real.norm();
  Eigen::Quaterniond qr, qd;
  qr.coeffs() = real / norm;
  qd.coeffs() = dual / norm;
  const Eigen::Quaterniond t = qd * qr.conjugate();
  Affine34 m;
  m.leftCols<3>() = qr.toRotationMatrix();
  m.col(3) = 2.0 * t.vec();
  return m;
}

std::vector<Affine34> blend_transforms(const skeleton::SkinWeights& weights, const std::vector<Eigen::Isometry3d>& bones,
                                       Skinning method) {
  const VertexBlend blend(weights, bones, method);
  std::vector<Affine34> M(weights.vertex_count());
  for (std::size_t v = 0; v < M.size(); ++v) M[v] = blend.at(v);
  return M;
}

TranslationBlend::TranslationBlend(const skeleton::SkinWeights& weights, const std::vector<Eigen::Isometry3d>& bones,
                                   Skinning method)
    : weights_(weights), method_(method) {
  if (method == Skinning::DualQuaternion) {
    rotations_.reserve(bones.size());
    for (const auto& T : bones) rotations_.push_back(to_dual(T).real);
  }
}

void TranslationBlend::add_transposed(std::size_t v, const Eigen::Vector3d& g, std::vector<Eigen::Vector3d>& out) const {
  if (method_ == Skinning::LinearBlend) {
    for (const auto* i = weights_.begin(v); i != weights_.end(v); ++i) out[static_cast<std::size_t>(i->bone)] += i->weight * g;
    return;
  }
  // The blend's signed weights and real part, exactly as blend_transforms forms them.
  const Eigen::Quaterniond& pivot = rotations_[static_cast<std::size_t>(weights_.begin(v)->bone)];
  Eigen::Vector4d real = Eigen::Vector4d::Zero();
  for (const auto* i = weights_.begin(v); i != weights_.end(v); ++i) {
    const Eigen::Quaterniond& r = rotations_[static_cast<std::size_t>(i->bone)];
    real += (r.coeffs().dot(pivot.coeffs()) < 0 ? -i->weight : i->weight) * r.coeffs();
  }
  const Eigen::Quaterniond conj_real(real(3), -real(0), -real(1), -real(2));
  const double norm2 = real.squaredNorm();
  for (const auto* i = weights_.begin(v); i != weights_.end(v); ++i) {
    const Eigen::Quaterniond& r = rotations_[static_cast<std::size_t>(i->bone)];
    const double s = (r.coeffs().dot(pivot.coeffs()) < 0 ? -i->weight : i->weight) / norm2;
    const Eigen::Quaterniond q = r * conj_real;
    // T^T g = s (w g + u x g): the transpose of (w I - [u]x).
    out[static_cast<std::size_t>(i->bone)] += s * (q.w() * g + q.vec().cross(g));
  }
}

MatrixX3d apply_transforms(const std::vector<Affine34>& M, const MatrixX3d& V) {
  if (static_cast<Eigen::Index>(M.size()) != V.rows())
    throw InvalidInputError("skinning: " + std::to_string(M.size()) + " transforms for " + std::to_string(V.rows()) +
                            " vertices");
  MatrixX3d P(V.rows(), 3);
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    P.row(v) = (M[v].leftCols<3>() * V.row(v).transpose() + M[v].col(3)).transpose();
  return P;
}

MatrixX3d apply_inverse_transforms(const std::vector<Affine34>& M, const MatrixX3d& P) {
  if (static_cast<Eigen::Index>(M.size()) != P.rows())
    throw InvalidInputError("skinning: " + std::to_string(M.size()) + " transforms for " + std::to_string(P.rows()) +
                            " vertices");
  MatrixX3d V(P.rows(), 3);
  for (Eigen::Index v = 0; v < P.rows(); ++v) {
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(M[v].leftCols<3>());
    if (!(std::abs(lu.determinant()) > 1e-12))
      throw SolverError("skinning: the blended transform of vertex " + std::to_string(v) + " is singular");
    V.row(v) = lu.solve(P.row(v).transpose() - M[v].col(3)).transpose();
  }
  return V;
}

}  // namespace mnk::pose
