#include "pose/posture.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace mnk::pose {
namespace {

TEST(Postures, TheBuiltInTableHasEveryProtocolPosture) {
  for (const char* name : {"rest", "standing", "seated", "elbow_flexed", "reach_forward", "span", "overhead", "tpose"})
    EXPECT_NO_THROW(find_posture(name)) << name;
  EXPECT_TRUE(find_posture("seated").seat);
  EXPECT_FALSE(find_posture("standing").seat);
  EXPECT_TRUE(find_posture("rest").rules.empty());
}

TEST(Postures, DotXRulesExpandToBothSidesMirrored) {
  const auto p = parse_postures("posture a\na upperarm01.X aim lowerarm01.X____head 0.5 -1 0\na spine01 rotate 1 2 3\n", "t");
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(p[0].rules.size(), 3u);
  EXPECT_EQ(p[0].rules[0].bone, "upperarm01.L");
  EXPECT_EQ(p[0].rules[0].joint, "lowerarm01.L____head");
  EXPECT_EQ(p[0].rules[1].bone, "upperarm01.R");
  EXPECT_GT(p[0].rules[0].value.x(), 0);
  EXPECT_DOUBLE_EQ(p[0].rules[1].value.x(), -p[0].rules[0].value.x());
  EXPECT_NEAR(p[0].rules[0].value.norm(), 1.0, 1e-15);
  EXPECT_EQ(p[0].rules[2].kind, RuleKind::Rotate);
}

TEST(Postures, UnknownPostureListsTheKnownOnes) {
  try {
    find_posture("kneeling");
    FAIL();
  } catch (const NotFoundError& e) {
    EXPECT_NE(std::string(e.what()).find("seated"), std::string::npos) << e.what();
  }
}

TEST(Postures, MalformedTablesGiveTheLine) {
  auto fails_at = [](const std::string& text, const std::string& fragment) {
    try {
      parse_postures(text, "t.txt");
      ADD_FAILURE() << text;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  fails_at("a b keep\n", "t.txt:1: rule for 'a' outside");
  fails_at("posture a\na b jump\n", "t.txt:2: unknown rule 'jump'");
  fails_at("posture a\na b aim j 0 0 0\n", "t.txt:2: the aim direction is zero");
  fails_at("posture a\na b aim j 0 x 0\n", "'x' is not a number");
  fails_at("posture a\nposture a\n", "declared twice");
  fails_at("posture a sit\n", "expected 'posture NAME [seat]'");
  fails_at("posture a\na b keep 1\n", "'keep' takes no arguments");
}

}  // namespace
}  // namespace mnk::pose
