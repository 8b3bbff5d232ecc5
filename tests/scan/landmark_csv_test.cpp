#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "io/mesh_io.h"
#include "scan/landmark_csv.h"

namespace mnk::scan {
namespace {

TEST(LandmarkCsv, ReadsRowsWithHeaderCommentsAndSpaces) {
  const auto p = parse_landmark_csv("name,x,y,z\n# picked by hand\n\ncrotch, 1.5 ,800,-2e1\r\nmenton,0,1500,90\n", "lm.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "crotch");
  EXPECT_DOUBLE_EQ(p[0].position.z(), -20.0);
  EXPECT_EQ(p[1].name, "menton");
}

TEST(LandmarkCsv, ReadsQuotedFieldsAsTheOneCsvReaderDoes) {
  const auto p = parse_landmark_csv("# \"hand\" picked, 2 rows\n\"crotch\",\"1.5\",800,2\nmenton,0,1500,90", "lm.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "crotch");
  EXPECT_DOUBLE_EQ(p[0].position.x(), 1.5);
  EXPECT_DOUBLE_EQ(p[1].position.z(), 90.0);
}

TEST(LandmarkCsv, ErrorsNameLineAndColumn) {
  try {
    parse_landmark_csv("name,x,y,z\ncrotch,1,x,3\n", "lm.csv");
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "lm.csv:2:10: coordinate y of 'crotch' is not a finite number");
  }
}

TEST(LandmarkCsv, RefusesMalformedRowsWithTheLine) {
  const char* bad[] = {"crotch,1,2\n",        "crotch,1,2,3,4\n",  ",1,2,3\n",        "crotch,1,x,3\n",
                       "crotch,1,nan,3\n",    "crotch,1,inf,3\n",  "cr otch,1,2,3\n", "a,1,2,3\na,1,2,3\n",
                       "crotch,1,2,3e999\n",  "crotch,,2,3\n"};
  for (const char* text : bad) {
    SCOPED_TRACE(text);
    try {
      parse_landmark_csv(text, "lm.csv");
      FAIL() << "accepted";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find("lm.csv:"), std::string::npos) << e.what();
    }
  }
}

TEST(LandmarkCsv, RefusesOverlongNamesAndTooManyRows) {
  EXPECT_THROW(parse_landmark_csv(std::string(kMaxLandmarkName + 1, 'a') + ",1,2,3\n", "lm"), ParseError);
  std::string many;
  for (std::size_t i = 0; i <= kMaxLandmarkRows; ++i) many += "p" + std::to_string(i) + ",1,2,3\n";
  EXPECT_THROW(parse_landmark_csv(many, "lm"), ParseError);
}

TEST(LandmarkCsv, FuzzSeedsAreAccepted) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MANIKIN_SOURCE_DIR) / "fuzz/corpus/landmarks")) {
    EXPECT_NO_THROW(parse_landmark_csv(io::read_file_bytes(e.path().string()), e.path().string()));
    ++n;
  }
  EXPECT_GE(n, 1);
}

}  // namespace
}  // namespace mnk::scan
