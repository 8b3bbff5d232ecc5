#include <gtest/gtest.h>

#include "body/template.h"
#include "mesh/validate.h"
#include "support/shared_fixtures.h"
#include "support/test_data.h"

namespace {


TEST(Template, IsTheClosedMakeHumanBodyInMillimetres) {
  const auto& t = mnk::test::template_body();
  EXPECT_EQ(t.mesh.V.rows(), 13380);
  EXPECT_EQ(t.mesh.F.rows(), 26756);
  const auto r = mnk::validate_mesh(t.mesh);
  EXPECT_TRUE(r.is_watertight);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.component_count, 1u);
  EXPECT_DOUBLE_EQ(t.mesh.V.col(1).minCoeff(), 0.0);                 // floor
  EXPECT_NEAR(t.mesh.V.col(1).maxCoeff(), 1665.9, 0.5);              // 166.6 cm body
  EXPECT_NEAR(t.mesh.V.col(0).maxCoeff(), -t.mesh.V.col(0).minCoeff(), 1e-9);  // x = 0 is the midline
}

TEST(Template, FacesForwardAlongPlusZWithLeftAtPlusX) {
  const auto& t = mnk::test::template_body();
  const auto& L = t.landmarks;
  const Eigen::Vector3d nose = mnk::measure::landmark_position(L[L.index("sellion")], t.mesh.V);
  const Eigen::Vector3d back = mnk::measure::landmark_position(L[L.index("opisthocranion")], t.mesh.V);
  EXPECT_GT(nose.z(), back.z());
  EXPECT_GT(mnk::measure::landmark_position(L[L.index("acromion_l")], t.mesh.V).x(), 0);
}

TEST(Template, QuadsAreFannedFromTheFirstCorner) {
  // Face 2q is (a b c) and 2q+1 is (a c d) of quad q: consecutive faces share corner a and edge a-c.
  const auto& F = mnk::test::template_body().mesh.F;
  for (Eigen::Index q = 0; q < 100; ++q) {
    EXPECT_EQ(F(2 * q, 0), F(2 * q + 1, 0));
    EXPECT_EQ(F(2 * q, 2), F(2 * q + 1, 1));
  }
}

TEST(Template, MirrorMapIsAnInvolutionThatMirrorsPositions) {
  const auto& t = mnk::test::template_body();
  double worst = 0;
  for (Eigen::Index v = 0; v < t.mesh.V.rows(); ++v) {
    const int32_t m = t.mirror[v];
    ASSERT_EQ(t.mirror[m], v);
    Eigen::Vector3d p = t.mesh.V.row(m);
    p.x() = -p.x();
    worst = std::max(worst, (p - t.mesh.V.row(v).transpose()).norm());
  }
  EXPECT_LT(worst, 0.01);  // mm
}

TEST(Template, ZUpExportIsARotation) {
  mnk::MatrixX3d V(1, 3);
  V << 1, 2, 3;
  const auto Z = mnk::body::to_up_axis(V, mnk::body::UpAxis::Z);
  EXPECT_EQ(Z(0, 0), 1);
  EXPECT_EQ(Z(0, 1), -3);
  EXPECT_EQ(Z(0, 2), 2);
  EXPECT_EQ(mnk::body::to_up_axis(V, mnk::body::UpAxis::Y), V);
}

TEST(Template, JointPointsReproduceTheJointCubes) {
  const auto& t = mnk::test::template_body();
  const auto& L = t.landmarks;
  for (const char* name : {"l-elbow", "r-knee", "l-shoulder", "pelvis"}) {
    std::string id = std::string("joint_") + name;
    for (auto& c : id) if (c == '-') c = '_';
    const Eigen::Vector3d p = mnk::measure::landmark_position(L[L.index(id)], t.mesh.V);
    for (const auto& j : t.joints) {
      if (j.name == name) {
        EXPECT_LT((p - j.position).norm(), 1e-6) << name;
      }
    }
  }
}

}  // namespace
