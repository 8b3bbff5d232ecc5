#include "iic/geometry.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::iic {

Eigen::Matrix3d face_frame(const MatrixX3d& V, const MatrixX3i& F, Eigen::Index f) {
  const Eigen::Vector3d p0 = V.row(F(f, 0)).transpose(), p1 = V.row(F(f, 1)).transpose(),
                        p2 = V.row(F(f, 2)).transpose();
  const Eigen::Vector3d e0 = p1 - p0, e2 = p2 - p0;
  const Eigen::Vector3d n = e0.cross(e2);
  const double scale = e0.squaredNorm() * e2.squaredNorm();
  if (!(n.squaredNorm() > 1e-28 * scale) || !(scale > 0))
    throw MeshError("face " + std::to_string(f) + " has zero area; IIC needs a frame per face");
  Eigen::Matrix3d frame;
  frame.col(0) = e0.normalized();
  frame.col(2) = n.normalized();
  frame.col(1) = frame.col(2).cross(frame.col(0));
  return frame;
}

std::array<Eigen::Vector3d, 3> local_edge_vectors(const Eigen::Vector3d& l, bool* flat) {
  // Corner 0 at the origin, corner 1 on +x, corner 2 above the x axis (counter-clockwise).
  const double c_raw = (l[0] * l[0] + l[2] * l[2] - l[1] * l[1]) / (2.0 * l[0] * l[2]);
  const double c = std::clamp(c_raw, -1.0, 1.0);
  if (flat) *flat = !(c_raw > -1.0 && c_raw < 1.0);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const Eigen::Vector3d p1(l[0], 0.0, 0.0), p2(l[2] * c, l[2] * s, 0.0);
  return {p1, Eigen::Vector3d(p2 - p1), Eigen::Vector3d(-p2)};
}

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& w) {
  // Rodrigues: I + (sin t / t) W + ((1 - cos t) / t^2) W^2, with series near t = 0.
  const double t2 = w.squaredNorm(), t = std::sqrt(t2);
  const double a = t < 1e-4 ? 1.0 - t2 / 6.0 : std::sin(t) / t;
  const double b = t < 1e-4 ? 0.5 - t2 / 24.0 : (1.0 - std::cos(t)) / t2;
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return Eigen::Matrix3d::Identity() + a * W + b * (W * W);
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  // Axis from the skew part, angle from atan2(|skew|, (tr - 1) / 2): exact away from pi, where
  // the skew part vanishes and the axis comes from the symmetric part instead.
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const double s = 0.5 * v.norm(), c = 0.5 * (R.trace() - 1.0);
  if (c > -0.99) {
    const double angle = std::atan2(s, c);
    return (s < 1e-12 ? 0.5 : 0.5 * angle / s) * v;
  }
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

namespace {

// Polar factor of X by Newton's iteration X <- (X + X^-T) / 2, with X^-T = [b x c, c x a, a x b]
// / det for the columns a, b, c of X. False (Q untouched) when the SVD must decide instead: det
// <= 1e-12 scale^3 (so sigma_min = det / (sigma_1 sigma_2) may be <= 1e-12 scale, the rank
// test), or no convergence in kMaxSteps. The first step is scaled (X <- (g X + X^-T / g) / 2,
// g = (|X^-1|_F / |X|_F)^1/2, Higham's Frobenius scaling), which removes a uniform scale of the
// frame at once: the least-squares frames of a decode are near-rotations times a scale. Near the
// polar factor Q, P = Q (I + E) with E symmetric goes to Q (I + E^2 / 2): a step that moves P by
// d leaves an error of about d^2 / 2, so once a step moves it by less than kConverged = 1e-8
// the result is the polar factor to rounding (< 1e-16), as the SVD gives it.
bool polar_rotation(const Eigen::Matrix3d& X, double scale, Eigen::Matrix3d& Q) {
  constexpr int kMaxSteps = 20;
  constexpr double kConverged = 1e-8;
  Eigen::Matrix3d P = X;
  for (int step = 0; step < kMaxSteps; ++step) {
    const Eigen::Vector3d a = P.col(0), b = P.col(1), c = P.col(2);
    const Eigen::Vector3d bc = b.cross(c);
    const double det = a.dot(bc);
    if (!(det > 1e-12 * scale * scale * scale)) return false;
    Eigen::Matrix3d inverse_transpose;
    inverse_transpose.col(0) = bc / det;
    inverse_transpose.col(1) = c.cross(a) / det;
    inverse_transpose.col(2) = a.cross(b) / det;
    const double g = step == 0 ? std::sqrt(std::sqrt(inverse_transpose.squaredNorm() / P.squaredNorm())) : 1.0;
    const Eigen::Matrix3d next = 0.5 * (g * P + inverse_transpose / g);
    const double moved = (next - P).cwiseAbs().maxCoeff();
    P = next;
    if (moved < kConverged) {
      Q = P;
      return true;
    }
  }
  return false;
}

}  // namespace

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& X, Orthonormalization method) {
  const double scale = X.norm();
  auto fail = [] { throw SolverError("a reconstructed face frame is rank deficient"); };
  if (!(scale > 0) || !std::isfinite(scale)) fail();
  Eigen::Matrix3d Q;
  switch (method) {
    case Orthonormalization::QR: {  // modified Gram-Schmidt in column order = QR, R_ii > 0
      Q.col(0) = X.col(0);
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d q = X.col(k);
        for (int j = 0; j < k; ++j) q -= Q.col(j).dot(q) * Q.col(j);
        const double nq = q.norm();
        if (!(nq > 1e-12 * scale)) fail();
        Q.col(k) = q / nq;
      }
      if (Q.determinant() < 0) Q.col(2) = -Q.col(2);  // X is near a rotation: cannot flip sign
      break;
    }
    case Orthonormalization::GramSchmidt: {
      const double nn = X.col(2).norm();
      if (!(nn > 1e-12 * scale)) fail();
      Q.col(2) = X.col(2) / nn;
      const Eigen::Vector3d a = X.col(1).cross(Q.col(2));
      if (!(a.norm() > 1e-12 * scale)) fail();
      Q.col(0) = a.normalized();
      Q.col(1) = Q.col(2).cross(Q.col(0));
      break;
    }
    case Orthonormalization::SVD: {
      // With det X > 0, U V^T is the polar factor of X, which Newton's iteration finds from X
      // itself at a fraction of a 3x3 SVD's cost. It converges quadratically, and in a few
      // steps from the near-rotations a decode produces. The rest go to the SVD: det X <= 0
      // (the det fix-up flips a column there), det X small enough that a singular value may
      // fail the rank test below, and the rare case that does not converge.
      if (polar_rotation(X, scale, Q)) break;
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(X, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Eigen::Vector3d sv = svd.singularValues();
      if (!(sv.minCoeff() > 1e-12 * scale)) fail();
      Eigen::Matrix3d U = svd.matrixU();
      if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) = -U.col(2);
      Q = U * svd.matrixV().transpose();
      break;
    }
    default:
      throw InvalidInputError("unknown orthonormalization method");
  }
  return Q;
}

double wrap_pi(double a) {
  const double two_pi = 2.0 * M_PI;
  double r = std::fmod(a + M_PI, two_pi);
  if (r < 0) r += two_pi;
  r -= M_PI;
  return r >= M_PI ? -M_PI : r;
}

double wrap_2pi(double a) {
  const double two_pi = 2.0 * M_PI;
  double r = std::fmod(a, two_pi);
  if (r < 0) r += two_pi;
  return r >= two_pi ? 0.0 : r;
}

}  // namespace mnk::iic
