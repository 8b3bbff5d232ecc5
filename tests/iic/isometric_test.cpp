// Isometric interpolation on an exactly isometric family: a tube wall bent at a joint. The
// surface is ruled, x(i, j) = c_i + z_j e_z, over a polyline c whose segments keep their length
// while the turning angles at the joint grow, so every edge length is the same in every member.
// IIC in-betweens keep the lengths; linear vertex blending shortens the bent part.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "iic/blend.h"
#include "iic/decode.h"
#include "iic_test_util.h"

namespace mnk::test {
namespace {

constexpr int kAlong = 40, kAround = 6;
constexpr int kJointFirst = 16, kJointLast = 24;  // segments that turn

TriMesh bent_wall(double bend_degrees) {
  TriMesh m;
  m.V.resize((kAlong + 1) * (kAround + 1), 3);
  const double turn = bend_degrees * M_PI / 180.0 / (kJointLast - kJointFirst);
  Eigen::Vector2d c(0, 0);
  double heading = 0;
  for (int i = 0; i <= kAlong; ++i) {
    for (int j = 0; j <= kAround; ++j) m.V.row(i * (kAround + 1) + j) << c.x(), c.y(), 0.15 * j;
    if (i >= kJointFirst && i < kJointLast) heading += turn;
    c += 0.1 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  }
  m.F.resize(2 * kAlong * kAround, 3);
  int f = 0;
  for (int i = 0; i < kAlong; ++i)
    for (int j = 0; j < kAround; ++j) {
      const int a = i * (kAround + 1) + j, b = a + kAround + 1;
      m.F.row(f++) << a, b, a + 1;
      m.F.row(f++) << a + 1, b, b + 1;
    }
  return m;
}

double max_relative_length_change(const Topology& t, const MatrixX3d& V, const MatrixX3d& ref) {
  double m = 0;
  for (Eigen::Index e = 0; e < t.edge_count(); ++e) {
    const double l0 = (ref.row(t.edges()(e, 0)) - ref.row(t.edges()(e, 1))).norm();
    const double l = (V.row(t.edges()(e, 0)) - V.row(t.edges()(e, 1))).norm();
    m = std::max(m, std::abs(l - l0) / l0);
  }
  return m;
}

TEST(IicIsometric, BentTubeInBetweensKeepEdgeLengths) {
  const TriMesh straight = bent_wall(0), bent = bent_wall(120);
  auto topo = std::make_shared<const iic::IicTopology>(straight.F, straight.V.rows());
  const iic::Coordinates a = iic::encode(topo->topology(), straight.V);
  const iic::Coordinates b = iic::encode(topo->topology(), bent.V);
  iic::Decoder dec(topo);
  double worst_iic = 0, worst_linear = 0;
  for (double t : {0.25, 0.5, 0.75}) {
    const MatrixX3d V = dec.decode(iic::blend({&a, &b}, {1 - t, t}));
    const MatrixX3d L = (1 - t) * straight.V + t * bent.V;
    worst_iic = std::max(worst_iic, max_relative_length_change(topo->topology(), V, straight.V));
    worst_linear = std::max(worst_linear, max_relative_length_change(topo->topology(), L, straight.V));
    // The IIC in-between is the family member bent by t * 120 degrees.
    EXPECT_LE(rigid_distance(V, bent_wall(120 * t).V), 1e-6 * bbox_diagonal(straight.V)) << "t = " << t;
  }
  std::printf("max relative edge-length change of in-betweens: IIC %.3g, linear vertex blend %.3g\n",
              worst_iic, worst_linear);
  EXPECT_LE(worst_iic, 0.005);
  EXPECT_GT(worst_linear, 0.05);  // linear blending shrinks the bend
}

}  // namespace
}  // namespace mnk::test
