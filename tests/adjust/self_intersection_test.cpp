// The crossing check on shapes with known answers.
#include <gtest/gtest.h>

#include "adjust/crossing_repair.h"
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

// A local fold (the nose tip pushed 25 mm into the face) is repaired locally: no crossing is
// left, and vertices far from it keep their change. A fold no local repair can undo (the arm
// 200 mm through the torso) ends as a share of the change that crosses nothing.
TEST(CrossingRepair, ALocalFoldIsRepairedLocallyAndADeepOneByAShare) {
  const auto& t = mnk::test::adjust_fixture().tmpl;
  const auto base = mnk::self_intersections(t.mesh.V, t.mesh.F);
  mnk::MatrixX3d V = t.mesh.V;
  Eigen::Index tip = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (V(v, 2) > V(tip, 2) && V(v, 1) > 1300) tip = v;  // the most forward point of the head
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if ((V.row(v) - t.mesh.V.row(tip)).norm() < 15) V(v, 2) -= 25;
  // Elsewhere a change the repair must keep: the legs 3 mm longer.
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (V(v, 1) < 700) V(v, 1) -= 3 * (700 - V(v, 1)) / 700;
  ASSERT_GT(mnk::introduced_intersections(base, mnk::self_intersections(V, t.mesh.F)).size(), 0u);
  const auto r = mnk::adjust::repair_introduced_crossings(
      t.mesh.V, V, t.mesh.F, base, mnk::introduced_intersections(base, mnk::self_intersections(V, t.mesh.F)));
  std::printf("nose: radius %.0f mm, %d vertices moved, share %.3f\n", r.radius, r.vertices_moved, r.share);
  EXPECT_TRUE(mnk::introduced_intersections(base, mnk::self_intersections(r.V, t.mesh.F)).empty());
  EXPECT_EQ(r.share, 1.0);
  EXPECT_GT(r.radius, 0.0);
  EXPECT_LE(r.vertices_moved, 2000);
  EXPECT_NEAR(r.V.col(1).minCoeff(), V.col(1).minCoeff(), 1e-9);  // the floor stays
  int far_changed = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if ((t.mesh.V.row(v) - t.mesh.V.row(tip)).norm() > 2 * r.radius + 15 && (r.V.row(v) - V.row(v)).norm() > 1e-9)
      ++far_changed;
  EXPECT_EQ(far_changed, 0);

  mnk::MatrixX3d arm = t.mesh.V;
  for (Eigen::Index v = 0; v < arm.rows(); ++v)
    if (arm(v, 0) > 250) arm(v, 0) -= 200;
  const auto deep = mnk::adjust::repair_introduced_crossings(
      t.mesh.V, arm, t.mesh.F, base, mnk::introduced_intersections(base, mnk::self_intersections(arm, t.mesh.F)));
  EXPECT_TRUE(mnk::introduced_intersections(base, mnk::self_intersections(deep.V, t.mesh.F)).empty());
  EXPECT_LT(deep.share, 1.0);
  EXPECT_EQ(deep.left, 0);
  // Nothing to repair: the body as given.
  const auto none = mnk::adjust::repair_introduced_crossings(t.mesh.V, t.mesh.V, t.mesh.F, base, {});
  EXPECT_EQ(none.radius, 0.0);
  EXPECT_EQ((none.V - t.mesh.V).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
