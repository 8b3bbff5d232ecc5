// The crossing check on shapes with known answers.
#include <gtest/gtest.h>

#include "adjust_fixture.h"
#include "mesh/self_intersection.h"
#include "support/test_data.h"

namespace {

TEST(SelfIntersection, ASphereDoesNotCrossItselfTwoOverlappingSpheresDo) {
  const mnk::TriMesh a = mnk::test::icosphere(2, 1.0);
  EXPECT_TRUE(mnk::self_intersections(a.V, a.F).empty());
  // Two copies, the second shifted by half a radius: one mesh of two interpenetrating spheres.
  mnk::TriMesh two;
  two.V.resize(2 * a.V.rows(), 3);
  two.V << a.V, (a.V.rowwise() + Eigen::RowVector3d(0.5, 0, 0));
  two.F.resize(2 * a.F.rows(), 3);
  two.F << a.F, (a.F.array() + static_cast<int32_t>(a.V.rows())).matrix();
  const auto pairs = mnk::self_intersections(two.V, two.F);
  EXPECT_GT(pairs.size(), 10u);
  for (const auto& [f, g] : pairs) {
    EXPECT_LT(f, a.F.rows());  // every crossing pairs a face of one sphere with one of the other
    EXPECT_GE(g, a.F.rows());
  }
  EXPECT_EQ(mnk::introduced_intersections(pairs, pairs).size(), 0u);
  EXPECT_EQ(mnk::introduced_intersections({}, pairs).size(), pairs.size());
}

TEST(SelfIntersection, TheTemplateIsCountedAndAPushedInArmIsFound) {
  const auto& t = mnk::test::adjust_fixture().tmpl;
  const auto base = mnk::self_intersections(t.mesh.V, t.mesh.F);
  std::printf("template: %zu crossing pairs\n", base.size());
  // Push every vertex left of the torso (the left arm, x > 250 mm) 200 mm towards the midline:
  // the arm goes through the torso.
  mnk::MatrixX3d V = t.mesh.V;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (V(v, 0) > 250) V(v, 0) -= 200;
  EXPECT_GT(mnk::introduced_intersections(base, mnk::self_intersections(V, t.mesh.F)).size(), 0u);
}

}  // namespace
