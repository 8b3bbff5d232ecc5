#include "mesh/validate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_data.h"

namespace mnk {
namespace {

TEST(Validate, ClosedSphereIsWatertightGenusZero) {
  const MeshReport r = validate_mesh(test::icosphere(2));
  EXPECT_TRUE(r.is_manifold);
  EXPECT_TRUE(r.is_oriented);
  EXPECT_TRUE(r.is_watertight);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.component_count, 1u);
  EXPECT_NEAR(r.bbox_max.x(), 1.0, 1e-12);
  EXPECT_NEAR(r.bbox_min.z(), -1.0, 1e-12);
}

TEST(Validate, TorusHasGenusOne) {
  const MeshReport r = validate_mesh(test::torus(16, 8, 2.0, 0.5));
  EXPECT_TRUE(r.is_watertight);
  EXPECT_EQ(r.genus, 1);
}

TEST(Validate, OpenGridReportsBoundary) {
  const MeshReport r = validate_mesh(test::grid(3));
  EXPECT_TRUE(r.is_oriented);
  EXPECT_FALSE(r.is_watertight);
  EXPECT_EQ(r.boundary_edge_count, 12u);
  EXPECT_EQ(r.boundary_loop_count, 1u);
  EXPECT_EQ(r.genus, -1);
}

TEST(Validate, FlippedFaceIsInconsistent) {
  TriMesh m = test::icosphere(1);
  std::swap(m.F(0, 1), m.F(0, 2));
  const MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.inconsistent_edge_count, 3u);
  EXPECT_TRUE(r.is_manifold);
  EXPECT_FALSE(r.is_oriented);
  EXPECT_FALSE(r.is_watertight);
}

TEST(Validate, NonManifoldEdgeAndVertex) {
  TriMesh m;
  m.V.resize(7, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 1, 1, 1, -1, -1, 1;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;  // three faces on edge (0,1)
  MeshReport r = validate_mesh(m);
  EXPECT_EQ(r.nonmanifold_edge_count, 1u);
  EXPECT_FALSE(r.is_manifold);

  // Two triangles touching at one vertex only: a non-manifold vertex ("bow tie").
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 5, 6;
  r = validate_mesh(m);
  EXPECT_EQ(r.nonmanifold_edge_count, 0u);
  EXPECT_EQ(r.nonmanifold_vertex_count, 1u);
  EXPECT_EQ(r.isolated_vertex_count, 2u);  // vertices 3 and 4
}

TEST(Validate, DegenerateAndNonFinite) {
  TriMesh m = test::icosphere(1);
  m.V.row(0) = m.V.row(1);
  m.V(5, 2) = std::nan("");
  const MeshReport r = validate_mesh(m);
  EXPECT_GE(r.degenerate_face_count, 1u);
  EXPECT_EQ(r.nonfinite_vertex_count, 1u);
  EXPECT_FALSE(r.is_watertight);
}

}  // namespace
}  // namespace mnk
