// align_rigidly (Eigen::umeyama) against the Kabsch solution the synthesizer used before, written
// out here as the reference: the same aligned points within 1e-9 mm on body-sized point sets.
#include "synth/rigid_align.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace mnk::synth {
namespace {

MatrixX3d kabsch_reference(const MatrixX3d& P, const MatrixX3d& Q) {
  const Eigen::RowVector3d cp = P.colwise().mean(), cq = Q.colwise().mean();
  const Eigen::Matrix3d H = (P.rowwise() - cp).transpose() * (Q.rowwise() - cq);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  MatrixX3d out = ((P.rowwise() - cp) * R.transpose()).rowwise() + cq;
  return out;
}

// 2,000 points in a body-sized box (mm).
MatrixX3d body_cloud(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-250, 250), y(0, 1800), z(-150, 150);
  MatrixX3d P(2000, 3);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) << x(rng), y(rng), z(rng);
  return P;
}

Eigen::Matrix3d rotation(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

TEST(RigidAlign, RecoversAnExactRigidMotion) {
  std::mt19937 rng(7);
  const MatrixX3d P = body_cloud(rng);
  const Eigen::RowVector3d t(120.0, -35.5, 800.25);
  const MatrixX3d Q = (P * rotation(0.7, -0.3, 2.1).transpose()).rowwise() + t;
  EXPECT_LT((align_rigidly(P, Q) - Q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RigidAlign, MatchesTheKabschReferenceOnNoisyPoints) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 5.0);
  for (int trial = 0; trial < 5; ++trial) {
    const MatrixX3d P = body_cloud(rng);
    MatrixX3d Q = (P * rotation(0.3 * trial, 0.1, -0.2 * trial).transpose()).rowwise() + Eigen::RowVector3d(5, 900, -40);
    for (Eigen::Index i = 0; i < Q.size(); ++i) Q.data()[i] += noise(rng);
    const MatrixX3d ours = align_rigidly(P, Q), reference = kabsch_reference(P, Q);
    EXPECT_LT((ours - reference).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

TEST(RigidAlign, NeverMirrors) {
  // Q is P mirrored in x: the best proper rotation, not the reflection, as the reference.
  std::mt19937 rng(3);
  const MatrixX3d P = body_cloud(rng);
  MatrixX3d Q = P;
  Q.col(0) *= -1.0;
  const MatrixX3d ours = align_rigidly(P, Q), reference = kabsch_reference(P, Q);
  EXPECT_LT((ours - reference).cwiseAbs().maxCoeff(), 1e-9);
  // Distances between points are kept (a rigid motion).
  EXPECT_NEAR((ours.row(0) - ours.row(1)).norm(), (P.row(0) - P.row(1)).norm(), 1e-9);
  EXPECT_GT((ours - Q).cwiseAbs().maxCoeff(), 1.0);  // no reflection reproduces Q
}

}  // namespace
}  // namespace mnk::synth
