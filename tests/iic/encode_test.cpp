// Encoding: the stated conventions hold, and the coordinates ignore rigid motions.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "iic/encode.h"
#include "iic/geometry.h"
#include "support/makehuman_bodies.h"
#include "support/test_data.h"

namespace mnk::test {
namespace {

TEST(IicEncode, ConventionsHoldOnEveryInteriorEdge) {
  const TriMesh m = torus(24, 12, 1.0, 0.4);
  const Topology topo(m.F, m.V.rows());
  const iic::Coordinates x = iic::encode(topo, m.V);
  for (Eigen::Index e = 0; e < topo.edge_count(); ++e) {
    const int32_t i = topo.edges()(e, 0), j = topo.edges()(e, 1);
    EXPECT_NEAR(x(e, 0), (m.V.row(j) - m.V.row(i)).norm(), 1e-14);
    ASSERT_GE(x(e, 1), -M_PI);
    ASSERT_LT(x(e, 1), M_PI);
    ASSERT_GE(x(e, 2), 0.0);
    ASSERT_LT(x(e, 2), 2 * M_PI);
    const Eigen::Matrix3d L = iic::face_frame(m.V, m.F, topo.edge_faces()(e, 0));
    const Eigen::Matrix3d R = iic::face_frame(m.V, m.F, topo.edge_faces()(e, 1));
    const Eigen::Vector3d axis = (m.V.row(j) - m.V.row(i)).transpose().normalized();
    // Eq. 4.4 in world axes, and its form in R's own coordinates.
    const Eigen::Matrix3d L4 = iic::rotation(axis, x(e, 1)) * iic::rotation(R.col(2), x(e, 2)) * R;
    EXPECT_LE((L4 - L).norm(), 1e-12) << "edge " << e;
    const Eigen::Matrix3d T = iic::relative_rotation(R.transpose() * axis, x(e, 1), x(e, 2));
    EXPECT_LE((R * T - L).norm(), 1e-12) << "edge " << e;
  }
}

// Decoding builds T for in-plane axes (z exactly 0) by a closed form; it must equal eq. 4.4's
// product of the two rotations.
TEST(IicEncode, RelativeRotationOfAnInPlaneAxisIsTheProductOfItsRotations) {
  for (int k = 0; k < 200; ++k) {
    const double a = 0.0317 * k * k, theta = -M_PI + 0.0313 * k, phi = 0.0311 * k;
    const Eigen::Vector3d e(std::cos(a), std::sin(a), 0.0);
    const Eigen::Matrix3d expected = iic::rotation(e, theta) * iic::rotation(Eigen::Vector3d::UnitZ(), phi);
    EXPECT_LE((iic::relative_rotation(e, theta, phi) - expected).norm(), 1e-14) << k;
  }
}

TEST(IicEncode, ThetaIsNegativeWhereConvex) {
  const TriMesh m = icosphere(2);
  const Topology topo(m.F, m.V.rows());
  const iic::Coordinates x = iic::encode(topo, m.V);
  EXPECT_LT(x.col(1).maxCoeff(), 0.0);
  EXPECT_GT(x.col(1).minCoeff(), -0.5);
}

TEST(IicEncode, InvariantToRigidMotions) {
  const TriMesh& body = makehuman_base_body();
  const Topology topo(body.F, body.V.rows());
  const iic::Coordinates x = iic::encode(topo, body.V);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1.0, 0.6).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(4.0, -7.5, 12.25);
  const MatrixX3d moved = (body.V * Q.transpose()).rowwise() + t;
  const iic::Coordinates y = iic::encode(topo, moved);
  Eigen::MatrixXd d = x - y;
  // Angles compare on the circle (phi near 0 may wrap to near 2 pi).
  for (Eigen::Index e = 0; e < d.rows(); ++e)
    for (int c = 1; c < 3; ++c) d(e, c) = iic::wrap_pi(d(e, c));
  EXPECT_LE(d.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(IicEncode, BoundaryEdgesCarryLengthOnly) {
  const TriMesh g = grid(4);
  const Topology topo(g.F, g.V.rows());
  const iic::Coordinates x = iic::encode(topo, g.V);
  for (Eigen::Index e = 0; e < topo.edge_count(); ++e) {
    EXPECT_GT(x(e, 0), 0.0);
    if (topo.is_boundary_edge(e)) {
      EXPECT_EQ(x(e, 1), 0.0);
      EXPECT_EQ(x(e, 2), 0.0);
    }
  }
}

TEST(IicEncode, BadInput) {
  const TriMesh s = icosphere(1);
  const Topology topo(s.F, s.V.rows());
  EXPECT_THROW(iic::encode(topo, s.V.topRows(s.V.rows() - 1)), InvalidInputError);
  MatrixX3d nan = s.V;
  nan(3, 1) = std::nan("");
  EXPECT_THROW(iic::encode(topo, nan), InvalidInputError);
  MatrixX3d flat = s.V;
  flat.row(s.F(0, 1)) = flat.row(s.F(0, 0));  // a zero-length edge, zero-area faces
  EXPECT_THROW(iic::encode(topo, flat), MeshError);
}

}  // namespace
}  // namespace mnk::test
