// Small geometric building blocks of IIC: face frames, a triangle laid out from its edge
// lengths, rotations about an axis, and the three orthonormalizations of thesis 4.2.
#pragma once

#include <Eigen/Core>
#include <array>

#include "mesh/tri_mesh.h"

namespace mnk::iic {

// Frame of face f: columns a (unit, along the first edge corner0 -> corner1), b = n x a,
// n (unit normal of the counter-clockwise corners). MeshError when the face has zero area.
Eigen::Matrix3d face_frame(const MatrixX3d& V, const MatrixX3i& F, Eigen::Index f);

// The directed edge vectors corner k -> corner (k+1)%3 of a triangle with edge lengths
// l[k] (= |corner k+1 - corner k|), in the face's own frame (x along a, y along b, z = 0).
// A triangle whose lengths break the triangle inequality is laid out flat (its corner-0
// cosine clamped to [-1, 1]); `flat` (may be null) is set when that happened.
std::array<Eigen::Vector3d, 3> local_edge_vectors(const Eigen::Vector3d& l, bool* flat = nullptr);

// Rotation by `angle` (right-handed) about the unit `axis`.
Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle);
// exp of the skew matrix of w, and its inverse log (|result| <= pi) for a rotation matrix.
Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& w);
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);

enum class Orthonormalization { QR = 0, GramSchmidt = 1, SVD = 2 };

// The rotation that orthonormalizes the near-rotation X = [a b n] (thesis 4.2):
//  QR: Q of X = QR with a positive diagonal (a kept, b then n orthogonalized);
//  GramSchmidt: n normalized and kept, a = normalize(b x n), b = n x a (the thesis's order);
//  SVD: U V^T, the nearest rotation in the Frobenius norm (det fixed to +1).
// SolverError when X is (numerically) rank deficient.
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& X, Orthonormalization method);

// Angle wrapped into [-pi, pi) and into [0, 2pi).
double wrap_pi(double a);
double wrap_2pi(double a);

}  // namespace mnk::iic
