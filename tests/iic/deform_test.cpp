// Deformation with handles (thesis 4.3.2): hard handles are met exactly, soft handles pull
// harder as their weight grows, and an orientational handle turns the mesh.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "iic/decode.h"
#include "iic_test_util.h"
#include "support/test_data.h"

namespace mnk::test {
namespace {

struct Sheet {
  TriMesh m = grid(10);
  std::shared_ptr<const iic::IicTopology> topo;
  iic::Coordinates x;
  int32_t corner0 = 0, corner1 = 0;
  Sheet() {
    topo = std::make_shared<const iic::IicTopology>(m.F, m.V.rows());
    x = iic::encode(topo->topology(), m.V);
    // Opposite corners of the unit square.
    m.V.col(0).minCoeff(&corner0);
    (m.V.col(0) + m.V.col(1)).maxCoeff(&corner1);
  }
};

TEST(IicDeform, HardPositionHandlesAreMet) {
  Sheet s;
  iic::Decoder dec(s.topo);
  iic::Handles h;
  const Eigen::Vector3d p0(0.0, 0.0, 0.0), p1(0.8, 0.7, 0.5);  // pull the corners closer, out of plane
  h.positions = {{s.corner0, p0, true, 1.0}, {s.corner1, p1, true, 1.0}};
  const MatrixX3d V = dec.decode(s.x, {}, h);
  EXPECT_LE((V.row(s.corner0).transpose() - p0).norm(), 1e-9);
  EXPECT_LE((V.row(s.corner1).transpose() - p1).norm(), 1e-9);
  EXPECT_TRUE(V.allFinite());
}

TEST(IicDeform, SoftPositionResidualFallsWithWeight) {
  Sheet s;
  iic::Decoder dec(s.topo);
  const Eigen::Vector3d p1(0.8, 0.7, 0.5);
  double previous = 1e300;
  for (double w : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    iic::Handles h;
    h.positions = {{s.corner0, Eigen::Vector3d::Zero(), true, 1.0}, {s.corner1, p1, false, w}};
    const double r = (dec.decode(s.x, {}, h).row(s.corner1).transpose() - p1).norm();
    EXPECT_LT(r, previous) << "weight " << w;
    previous = r;
  }
  EXPECT_LT(previous, 0.05);
}

TEST(IicDeform, HardFrameHandleRotatesTheShape) {
  const TriMesh m = icosphere(2);
  auto topo = std::make_shared<const iic::IicTopology>(m.F, m.V.rows());
  const iic::Coordinates x = iic::encode(topo->topology(), m.V);
  iic::Decoder dec(topo);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const int32_t f = 17, v = m.F(17, 0);
  iic::Handles h;
  h.frames = {{f, Q * iic::face_frame(m.V, m.F, f), true, 1.0}};
  h.positions = {{v, m.V.row(v).transpose(), true, 1.0}};
  const MatrixX3d V = dec.decode(x, {}, h);
  // Consistent coordinates and one frame: the result is the sphere turned by Q about vertex v.
  const MatrixX3d expect = ((m.V.rowwise() - m.V.row(v)) * Q.transpose()).rowwise() + m.V.row(v);
  EXPECT_LE((V - expect).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((iic::face_frame(V, m.F, f) - h.frames[0].frame).norm(), 1e-9);
}

TEST(IicDeform, TwoFrameHandlesTwistAndSoftFramesPull) {
  Sheet s;
  iic::Decoder dec(s.topo);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const int32_t f_far = static_cast<int32_t>(s.m.F.rows()) - 1;
  const Eigen::Matrix3d target = Q * iic::face_frame(s.m.V, s.m.F, f_far);
  iic::Handles hard;
  hard.frames = {{0, iic::face_frame(s.m.V, s.m.F, 0), true, 1.0}, {f_far, target, true, 1.0}};
  iic::DecodeReport rep;
  const MatrixX3d V = dec.decode(s.x, {}, hard, &rep);
  ASSERT_TRUE(V.allFinite());
  // The far face turns toward its target; the fixed face keeps its frame.
  const double turned = (iic::face_frame(V, s.m.F, f_far) - target).norm();
  EXPECT_LT(turned, (iic::face_frame(s.m.V, s.m.F, f_far) - target).norm() * 0.5);
  // Hard frames fix the frame solve exactly; the vertex solve then spreads the twist over the
  // sheet in the least-squares sense, so the fixed corner's triangle turns a little (0.16 measured).
  EXPECT_LE((iic::face_frame(V, s.m.F, 0) - hard.frames[0].frame).norm(), 0.25);
  double previous = 1e300;
  for (double w : {0.1, 1.0, 10.0, 100.0}) {
    iic::Handles soft = hard;
    soft.frames[1].hard = false;
    soft.frames[1].weight = w;
    const double r = (iic::face_frame(dec.decode(s.x, {}, soft), s.m.F, f_far) - target).norm();
    EXPECT_LT(r, previous) << "weight " << w;
    previous = r;
  }
}

}  // namespace
}  // namespace mnk::test
