#include "io/off_format.h"

#include <gtest/gtest.h>

#include "io/io_test_support.h"

namespace mnk::io {
namespace {

using test::awkward_mesh;
using test::parse_error;

std::string off_error(std::string_view bytes) { return parse_error(bytes, Format::Off, "bad.off"); }

TEST(Off, CommentsPolygonsAndColours) {
  const TriMesh m = parse_off(
      "# a square and a triangle\nOFF\n\n5 2 0 # counts\n0 0 0\n1 0 0\n1 1 0 # corner\n0 1 0\n2 2 2\n"
      "4 0 1 2 3 255 0 0\n3 1 4 2\n",
      "square.off");
  ASSERT_EQ(m.vertex_count(), 5u);
  EXPECT_EQ(m.V.row(4), Eigen::RowVector3d(2, 2, 2));
  ASSERT_EQ(m.face_count(), 3u);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));  // fan of the quad
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(1, 4, 2));
}

TEST(Off, CountsOnTheKeywordLineOrWithoutKeywordAndVertexColours) {
  const std::string body = "0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n";
  for (const char* head : {"OFF 3 1 0\n", "3 1\n", "COFF\n3 1 3\n", "  CNOFF\r\n3 1 3\r\n"}) {
    SCOPED_TRACE(head);
    const TriMesh m = parse_off(std::string(head) + body, "variants.off");
    EXPECT_EQ(m.vertex_count(), 3u);
    EXPECT_EQ(m.face_count(), 1u);
    EXPECT_EQ(m.V.row(1), Eigen::RowVector3d(1, 0, 0));
  }
}

TEST(Off, RoundTripIsExact) {
  const TriMesh m = awkward_mesh();
  const std::string text = format_off(m);
  EXPECT_EQ(text.substr(0, 4), "OFF\n");
  const TriMesh back = parse_off(text, "roundtrip.off");
  EXPECT_EQ(back.V, m.V);
  EXPECT_EQ(back.F, m.F);
}

TEST(Off, MalformedInputNamesTheLine) {
  EXPECT_EQ(off_error(""), "bad.off:1: the file has no OFF header");
  EXPECT_EQ(off_error("# nothing\n\n"), "bad.off:2: the file has no OFF header");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "bad.off:6: face 0 uses vertex index 3, outside [0, 3)");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), "bad.off:6: face 0 uses vertex index -1, outside [0, 3)");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), "bad.off:4: vertex 1 has a non-finite coordinate");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n# pad\n"), "bad.off:4: vertex 1 has fewer than 3 coordinates");
  EXPECT_EQ(off_error("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n          \n"),
            "bad.off:7: the file ends after 1 of 2 faces (truncated?)");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
            "bad.off:7: unexpected data after the 1 faces the header announces");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"), "bad.off:6: face 0 announces 4 corners but lists 3");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n# pad\n"), "bad.off:6: face 0 has 2 corners, needs at least 3");
  EXPECT_EQ(off_error("OFF\n3 -1 0\n"), "bad.off:2: expected the counts 'VERTICES FACES [EDGES]' (non-negative integers)");
  EXPECT_EQ(off_error("OFF\n3 1 0 7\n"), "bad.off:2: expected the counts 'VERTICES FACES [EDGES]' (non-negative integers)");
  EXPECT_EQ(off_error("OFF BINARY\n"), "bad.off:1: binary OFF is not supported; only the text form is");
  EXPECT_EQ(off_error("4OFF\n"), "bad.off:1: '4OFF' (4-D or n-D OFF) is not supported; only 3-D OFF is");
  EXPECT_EQ(off_error("OFF\n# only comments\n"), "bad.off:2: the file ends before the vertex and face counts");
}

TEST(Off, HugeCountsAreRefusedBeforeAllocating) {
  EXPECT_EQ(off_error("OFF\n1000000000000 1 0\n0 0 0\n"),
            "bad.off:2: the header announces 1000000000000 vertices and 1 faces, which need at least 6000000000008 "
            "bytes, but only 6 follow");
  EXPECT_EQ(off_error("OFF\n0 9223372036854775807 0\n"),
            "bad.off:2: the header announces 0 vertices and 9223372036854775807 faces, which need at least "
            "18446744073709551615 bytes, but only 0 follow");
}

}  // namespace
}  // namespace mnk::io
