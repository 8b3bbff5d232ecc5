// IIC encoding (thesis 4.1.1, eq. 4.2-4.4). Conventions, per edge e of Topology::edges()
// with i = edges(e,0) < j = edges(e,1):
//  - L = edge_faces(e,0), the face in which the edge runs i -> j; R = edge_faces(e,1), the
//    face in which it runs j -> i. The axis is e_ij = (v_j - v_i) / |v_j - v_i|.
//  - Face frames (geometry.h face_frame): a along the face's first edge, n the unit normal,
//    b = n x a; written as 3x3 matrices with columns a, b, n.
//  - theta in [-pi, pi): the right-handed angle about e_ij from n_R to n_L (< 0 where convex).
//  - phi in [0, 2pi): the right-handed angle about n_R from a_R to a_L', where
//    L' = Rot(e_ij, -theta) L has R's normal.
//  Then L = Rot(e_ij, theta) Rot(n_R, phi) R (eq. 4.4); in R's own coordinates
//  L = R * relative_rotation(...) below.
//  - Boundary edges carry the length only; their theta and phi are stored as 0 and ignored.
#pragma once

#include <Eigen/Core>

#include "mesh/topology.h"
#include "mesh/tri_mesh.h"

namespace mnk::iic {

// #E by 3 rows (l, theta, phi), one per edge of Topology::edges().
using Coordinates = MatrixX3d;

// InvalidInputError when V has the wrong row count or a non-finite entry; MeshError when a
// face has zero area.
Coordinates encode(const Topology& topology, const MatrixX3d& V);

// T with L = R T for an interior edge: Rot(e_loc, theta) Rot(z, phi), where e_loc is the unit
// direction i -> j in R's frame (minus R's own directed edge vector that the edge is).
Eigen::Matrix3d relative_rotation(const Eigen::Vector3d& e_loc, double theta, double phi);

}  // namespace mnk::iic
