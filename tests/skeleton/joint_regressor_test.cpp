#include "skeleton/joint_regressor.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "regressor_training.h"
#include "skeleton/body_rig.h"
#include "support/test_data.h"

namespace mnk::skeleton {
namespace {

const Rig& default_rig() {
  static const Rig rig = read_rig(default_rig_path(test::shared_dir()), kRigVertexLimit);
  return rig;
}

const test::RegressorBodies& bodies() {
  static const test::RegressorBodies b = test::regressor_bodies(test::shared_dir());
  return b;
}

TEST(JointRegressor, CommittedTableIsLearnedAndWithin5mmMeanOnHeldOutCompositions) {
  const JointRegressor r(default_rig(), parse_regressor_table(builtin_regressor_text(), "builtin"), kRigBodyVertices);
  const auto e = test::regressor_error(default_rig(), r, bodies().test);
  std::printf("held-out joint error: mean %.3f mm, max %.3f mm (%s) over %zu bodies\n", e.mean_mm, e.max_mm,
              e.worst_joint.c_str(), bodies().test.size());
  EXPECT_LE(e.mean_mm, 5.0);
  // The worst joints are the breasts': MakeHuman's breast and bust targets move the surface
  // but not the breast cubes.
  EXPECT_LE(e.max_mm, 40.0);

  // The committed table is what the learning gives (one test: the bodies take ~9 s to compose).
  const RegressorTable learned = test::learn_builtin_table(default_rig(), bodies());
  const RegressorTable committed = parse_regressor_table(builtin_regressor_text(), "src/skeleton/joint_regressor.txt");
  ASSERT_EQ(committed.joints.size(), learned.joints.size())
      << "src/skeleton/joint_regressor.txt is stale: run manikin_joint_regressor_tool --write";
  for (std::size_t j = 0; j < learned.joints.size(); ++j) {
    const auto& [name, terms] = learned.joints[j];
    ASSERT_EQ(committed.joints[j].first, name);
    const JointTerms& c = committed.joints[j].second;
    ASSERT_EQ(c.size(), terms.size()) << name << ": run manikin_joint_regressor_tool --write";
    for (std::size_t k = 0; k < c.size(); ++k) {
      EXPECT_EQ(c[k].first, terms[k].first) << name;
      EXPECT_NEAR(c[k].second, terms[k].second, 2e-6) << name;
    }
  }
}

TEST(JointRegressor, EveryJointIsAConvexCombinationSoItMovesWithTheBody) {
  const JointRegressor r(default_rig(), parse_regressor_table(builtin_regressor_text(), "builtin"), kRigBodyVertices);
  ASSERT_EQ(r.joint_count(), default_rig().joints.size());
  const MatrixX3d V = bodies().test.front().topRows(kRigBodyVertices);
  MatrixX3d moved = V;
  moved.rowwise() += Eigen::RowVector3d(12.5, -3.0, 7.25);
  const MatrixX3d a = r.joints(V), b = r.joints(moved);
  for (Eigen::Index j = 0; j < a.rows(); ++j) {
    EXPECT_NEAR((b.row(j) - a.row(j) - Eigen::RowVector3d(12.5, -3.0, 7.25)).norm(), 0.0, 1e-9);
    double sum = 0;
    for (const auto& [v, w] : r.terms(static_cast<int>(j))) {
      EXPECT_GE(w, 0.0);
      sum += w;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  EXPECT_THROW(r.joints(V.topRows(100)), InvalidInputError);
}

TEST(JointRegressor, MalformedTablesGivePreciseErrors) {
  EXPECT_THROW(parse_regressor_table("a 1\n", "t"), ParseError);
  EXPECT_THROW(parse_regressor_table("a x 0.5\n", "t"), ParseError);
  EXPECT_THROW(parse_regressor_table("a 1 0.5 7\n", "t"), ParseError);
  try {
    parse_regressor_table("# c\na 1 zz\n", "t.txt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("t.txt:2:"), std::string::npos) << e.what();
  }
  RegressorTable t = parse_regressor_table(builtin_regressor_text(), "builtin");
  RegressorTable missing = t;
  missing.joints.pop_back();
  EXPECT_THROW(JointRegressor(default_rig(), missing, kRigBodyVertices), InvalidInputError);
  RegressorTable unknown = t;
  unknown.joints.emplace_back("no-such-joint", JointTerms{{0, 1.0}});
  EXPECT_THROW(JointRegressor(default_rig(), unknown, kRigBodyVertices), InvalidInputError);
  RegressorTable bad_sum = t;
  bad_sum.joints.front().second.front().second += 0.1;
  EXPECT_THROW(JointRegressor(default_rig(), bad_sum, kRigBodyVertices), InvalidInputError);
  RegressorTable bad_vertex = t;
  bad_vertex.joints.front().second.front().first = 13380;
  EXPECT_THROW(JointRegressor(default_rig(), bad_vertex, kRigBodyVertices), InvalidInputError);
}

}  // namespace
}  // namespace mnk::skeleton
