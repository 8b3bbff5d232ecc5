// Helpers shared by the IIC tests.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "mesh/tri_mesh.h"

namespace mnk::test {

inline double bbox_diagonal(const MatrixX3d& V) {
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

// Max vertex distance between A and B after the best rigid motion of A onto B (Kabsch).
inline double rigid_distance(const MatrixX3d& A, const MatrixX3d& B) {
  const Eigen::RowVector3d ca = A.colwise().mean(), cb = B.colwise().mean();
  const Eigen::MatrixXd A0 = A.rowwise() - ca, B0 = B.rowwise() - cb;
  const Eigen::Matrix3d H = A0.transpose() * B0;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  const Eigen::MatrixXd moved = (A0 * R.transpose()).rowwise() + cb;
  return (moved - B).rowwise().norm().maxCoeff();
}

}  // namespace mnk::test
