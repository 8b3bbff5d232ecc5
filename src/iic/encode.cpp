#include "iic/encode.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "iic/geometry.h"

namespace mnk::iic {

Eigen::Matrix3d relative_rotation(const Eigen::Vector3d& e_loc, double theta, double phi) {
  // Rot(e, theta) Rot(z, phi) written out for an axis in the face's plane (e_z = 0), the one
  // case decoding needs for every interior edge; any other axis takes the general product.
  if (e_loc.z() != 0.0) return rotation(e_loc, theta) * rotation(Eigen::Vector3d::UnitZ(), phi);
  const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
  const double ex = e_loc.x(), ey = e_loc.y(), k = 1.0 - ct;
  // Columns of Rot(e, theta): Rodrigues with e e^T and [e]x of an in-plane axis.
  const Eigen::Vector3d r0(ct + k * ex * ex, k * ex * ey, -st * ey);
  const Eigen::Vector3d r1(k * ex * ey, ct + k * ey * ey, st * ex);
  Eigen::Matrix3d T;
  T.col(0) = cp * r0 + sp * r1;
  T.col(1) = cp * r1 - sp * r0;
  T.col(2) = Eigen::Vector3d(st * ey, -st * ex, ct);
  return T;
}

Coordinates encode(const Topology& topology, const MatrixX3d& V) {
  if (V.rows() != topology.vertex_count())
    throw InvalidInputError("IIC encode: the mesh has " + std::to_string(V.rows()) +
                            " vertices, the topology " + std::to_string(topology.vertex_count()));
  if (!V.allFinite()) throw InvalidInputError("IIC encode: vertex positions are not all finite");
  const MatrixX3i& F = topology.faces();
  std::vector<Eigen::Matrix3d> frames(static_cast<std::size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) frames[static_cast<std::size_t>(f)] = face_frame(V, F, f);

  const MatrixX2i& E = topology.edges();
  const MatrixX2i& EF = topology.edge_faces();
  Coordinates x(E.rows(), 3);
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const Eigen::Vector3d d = (V.row(E(e, 1)) - V.row(E(e, 0))).transpose();
    const double l = d.norm();
    if (!(l > 0)) throw MeshError("IIC encode: edge " + std::to_string(e) + " has zero length");
    x(e, 0) = l;
    x(e, 1) = x(e, 2) = 0.0;
    if (topology.is_boundary_edge(e)) continue;
    const Eigen::Matrix3d& L = frames[static_cast<std::size_t>(EF(e, 0))];
    const Eigen::Matrix3d& R = frames[static_cast<std::size_t>(EF(e, 1))];
    const Eigen::Vector3d axis = d / l;
    const Eigen::Vector3d nR = R.col(2), nL = L.col(2);
    // Both normals are perpendicular to the axis, so (y, x) is (sin, cos) of theta up to a
    // common scale: a_L turns back by theta with Rodrigues' formula and no further trig.
    const double y = axis.dot(nR.cross(nL)), xc = nR.dot(nL), r = std::hypot(y, xc);
    const double theta = wrap_pi(std::atan2(y, xc));
    const double c = r > 0 ? xc / r : 1.0, sn = r > 0 ? y / r : 0.0;
    const Eigen::Vector3d aL = L.col(0);
    const Eigen::Vector3d aL1 = c * aL - sn * axis.cross(aL) + (1.0 - c) * axis.dot(aL) * axis;
    const Eigen::Vector3d aR = R.col(0);
    x(e, 1) = theta;
    x(e, 2) = wrap_2pi(std::atan2(nR.dot(aR.cross(aL1)), aR.dot(aL1)));
  }
  return x;
}

}  // namespace mnk::iic
