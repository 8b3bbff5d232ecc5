#include "io/target_format.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "support/test_data.h"

namespace mnk::io {
namespace {

TEST(TargetFormat, ParsesAndSorts) {
  const MorphTarget t = parse_target("# header\n5 .1 -.2 0.3\n2 1 2 3\n", "t", 10);
  ASSERT_EQ(t.index, (std::vector<int32_t>{2, 5}));
  EXPECT_EQ(t.delta.row(0), Eigen::RowVector3d(1, 2, 3));
  EXPECT_EQ(t.delta.row(1), Eigen::RowVector3d(0.1, -0.2, 0.3));
}

TEST(TargetFormat, RejectsBadLines) {
  EXPECT_THROW(parse_target("12 0 0 0\n", "t", 10), ParseError);
  EXPECT_THROW(parse_target("1 0 0\n", "t", 10), ParseError);
  EXPECT_THROW(parse_target("1 0 0 nan\n", "t", 10), ParseError);
  EXPECT_THROW(parse_target("1 0 0 0\n1 1 1 1\n", "t", 10), ParseError);
  EXPECT_THROW(read_target("/nonexistent.target", 10), IoError);
}

TEST(TargetFormat, ReadsAShippedTarget) {
  const std::string path = mnk::test::shared_dir() + "/data/makehuman-hm08/targets/macrodetails/african-female-young.target";
  if (!std::ifstream(path)) GTEST_SKIP() << "no shared data";
  const MorphTarget t = read_target(path, 19158);
  EXPECT_GT(t.index.size(), 1000u);
}

}  // namespace
}  // namespace mnk::io
