#include "mesh/topology.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_data.h"

namespace mnk {
namespace {

TEST(Topology, IcosphereCountsAndAdjacency) {
  const TriMesh m = test::icosphere(2);
  const Topology t(m.F, m.V.rows());
  EXPECT_EQ(t.edge_count(), m.F.rows() * 3 / 2);
  EXPECT_EQ(t.boundary_edge_count(), 0);
  EXPECT_EQ(t.euler_characteristic(), 2);
  for (Eigen::Index f = 0; f < t.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int e = t.face_edges()(f, k);
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      ASSERT_EQ(std::min(a, b), t.edges()(e, 0));
      ASSERT_EQ(std::max(a, b), t.edges()(e, 1));
      // The face sits on the side matching its direction of traversal.
      ASSERT_EQ(t.edge_faces()(e, a < b ? 0 : 1), f);
    }
  const auto& off = t.vertex_adjacency_offsets();
  EXPECT_EQ(off.back(), 2 * t.edge_count());
}

TEST(Topology, GridHasOneBoundaryLoop) {
  const TriMesh m = test::grid(4);
  const Topology t(m.F, m.V.rows());
  const auto loops = t.boundary_loops();
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 16u);
  EXPECT_EQ(t.boundary_edge_count(), 16);
  EXPECT_EQ(t.euler_characteristic(), 1);
}

TEST(Topology, TorusEulerIsZero) {
  const TriMesh m = test::torus(12, 8, 2.0, 0.5);
  EXPECT_EQ(Topology(m.F, m.V.rows()).euler_characteristic(), 0);
}

TEST(Topology, RejectsNonManifoldEdge) {
  MatrixX3i F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(Topology(F, 5), MeshError);
}

TEST(Topology, RejectsInconsistentOrientation) {
  MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 1, 3;  // both traverse 0 -> 1
  EXPECT_THROW(Topology(F, 4), MeshError);
}

TEST(Topology, RejectsBadIndexAndRepeatedCorner) {
  MatrixX3i F(1, 3);
  F << 0, 1, 7;
  EXPECT_THROW(Topology(F, 3), InvalidInputError);
  F << 0, 1, 1;
  EXPECT_THROW(Topology(F, 3), MeshError);
}

}  // namespace
}  // namespace mnk
