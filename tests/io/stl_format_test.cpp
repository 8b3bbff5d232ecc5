#include "io/stl_format.h"

#include <gtest/gtest.h>

#include <limits>

#include "io/binary_io.h"
#include "io/io_test_support.h"

namespace mnk::io {
namespace {

using test::awkward_mesh;
using test::expect_same_corner_positions;
using test::parse_error;

std::string stl_error(std::string_view bytes) { return parse_error(bytes, Format::Stl, "bad.stl"); }

const char* kTwoFacets =
    "solid square\n"
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 1 1 0\n endloop\nendfacet\n"
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 1 0\n  vertex -0 1 0\n endloop\nendfacet\n"
    "endsolid square\n";

TEST(Stl, AsciiWeldsEqualPositionsInOrderOfFirstAppearance) {
  const TriMesh m = parse_stl(kTwoFacets, "square.stl");
  ASSERT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.V.row(0), Eigen::RowVector3d(0, 0, 0));
  EXPECT_EQ(m.V.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(m.V.row(2), Eigen::RowVector3d(1, 1, 0));
  EXPECT_EQ(m.V.row(3), Eigen::RowVector3d(0, 1, 0));
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
}

TEST(Stl, NegativeZeroWeldsWithZero) {
  const TriMesh m = parse_stl(
      "solid z\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex -0 -0 -0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid z\n",
      "zero.stl");
  EXPECT_EQ(m.vertex_count(), 3u);
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 1));
}

TEST(Stl, AsciiRoundTripIsExact) {
  const TriMesh m = awkward_mesh();
  const TriMesh back = parse_stl(format_stl(m, Encoding::Ascii), "roundtrip.stl");
  expect_same_corner_positions(m, back);  // tolerance 0: bit-exact doubles
}

TEST(Stl, BinaryRoundTripIsExactForFloatRepresentableMeshes) {
  // Grid coordinates are multiples of 1/8 and icosphere ones are rounded to float first.
  TriMesh m = mnk::test::icosphere(2, 1.5);
  m.V = m.V.cast<float>().cast<double>();
  for (const TriMesh& mesh : {m, mnk::test::grid(8)}) {
    const std::string bytes = format_stl(mesh, Encoding::BinaryLE);
    ASSERT_EQ(bytes.size(), 84 + 50 * mesh.face_count());
    ASSERT_NE(bytes.substr(0, 5), "solid");
    expect_same_corner_positions(mesh, parse_stl(bytes, "roundtrip.stl"));
  }
}

TEST(Stl, BinaryRoundTripRoundsDoublesToFloat) {
  const TriMesh m = mnk::test::icosphere(2, 0.123456789);
  const TriMesh back = parse_stl(format_stl(m, Encoding::BinaryLE), "float.stl");
  // float32 keeps 24 bits: half an ulp of 0.12 is below 4e-9.
  expect_same_corner_positions(m, back, 4e-9);
}

TEST(Stl, BinaryWhoseHeaderStartsWithSolidIsReadAsBinary) {
  std::string bytes = format_stl(mnk::test::grid(2), Encoding::BinaryLE);
  bytes.replace(0, 11, "solid cube ");
  const TriMesh m = parse_stl(bytes, "solidworks.stl");
  EXPECT_EQ(m.face_count(), 8u);
  EXPECT_EQ(m.vertex_count(), 9u);
}

TEST(Stl, BinaryErrorsNameTheByteOffset) {
  const std::string good = format_stl(mnk::test::grid(1), Encoding::BinaryLE);  // 2 triangles
  ASSERT_EQ(good.size(), 184u);
  EXPECT_EQ(stl_error(good.substr(0, 183)),
            "bad.stl: byte 80: the header announces 2 triangles, which take 184 bytes, but the file has 183 (truncated?)");
  EXPECT_EQ(stl_error(good + "xx"), "bad.stl: byte 80: the header announces 2 triangles, which take 184 bytes, but "
                                    "the file has 186 (wrong count or trailing data)");
  EXPECT_EQ(stl_error(good.substr(0, 40)),
            "bad.stl: byte 40: the file ends inside the 84-byte binary STL header (40 bytes; truncated?)");
  // A billion triangles announced in a 184-byte file: refused from the size, nothing allocated.
  std::string huge = good;
  huge.replace(80, 4, std::string("\x00\xca\x9a\x3b", 4));
  EXPECT_EQ(stl_error(huge), "bad.stl: byte 80: the header announces 1000000000 triangles, which take 50000000084 "
                             "bytes, but the file has 184 (truncated?)");
  std::string nan = good;
  std::string v;
  append_value<float>(v, std::numeric_limits<float>::infinity(), false);
  nan.replace(84 + 50 + 12 + 12 + 4, 4, v);  // triangle 1, corner 1, y
  EXPECT_EQ(stl_error(nan), "bad.stl: byte 162: triangle 1 has a non-finite coordinate");
  // A binary-looking file (NUL bytes) whose header says "solid" is judged as binary.
  std::string solid = good.substr(0, 150);
  solid.replace(0, 5, "solid");
  EXPECT_EQ(stl_error(solid),
            "bad.stl: byte 80: the header announces 2 triangles, which take 184 bytes, but the file has 150 (truncated?)");
}

TEST(Stl, AsciiErrorsNameTheLine) {
  const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  EXPECT_EQ(stl_error("solid a\n"), "bad.stl:2: the file ends inside a solid: 'endsolid' is missing (truncated?)");
  EXPECT_EQ(stl_error("solid a\n" + facet + "endsolid a\nsolid b\n"),
            "bad.stl:11: the file ends inside a solid: 'endsolid' is missing (truncated?)");
  EXPECT_EQ(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0"),
            "bad.stl:5: the file ends inside a facet vertex (truncated?)");
  EXPECT_EQ(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                      "vertex 1 1 0\nendloop\nendfacet\nendsolid a\n"),
            "bad.stl:7: expected 'endloop' after the third vertex of a facet, found 'vertex'");
  EXPECT_EQ(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 nan 0\n"),
            "bad.stl:4: facet 0 has a non-finite coordinate");
  EXPECT_EQ(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0,5 0\n"),
            "bad.stl:4: '0,5' is not a number in a facet vertex");
  EXPECT_EQ(stl_error("solid a\nfacet normal 0 0 1\nouter"), "bad.stl:3: the file ends after 'outer' (truncated?)");
  EXPECT_EQ(stl_error("solid a\nendsolid a\nbanana\n"), "bad.stl:3: expected 'solid' after 'endsolid', found 'banana'");
}

// Several writers end an ASCII STL after the last complete facet, without "endsolid": the
// facets are all there, so the mesh is read, and the reader says what it accepted.
TEST(Stl, AsciiWithoutEndsolidAfterACompleteFacetIsReadWithAWarning) {
  const std::string full = kTwoFacets;
  const std::string cut = full.substr(0, full.find("endsolid"));
  ReadWarnings warnings, none;
  const TriMesh m = parse_stl(cut, "cut.stl", &warnings);
  const TriMesh whole = parse_stl(full, "whole.stl", &none);
  EXPECT_EQ(m.V, whole.V);
  EXPECT_EQ(m.F, whole.F);
  EXPECT_TRUE(none.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "cut.stl:16: the file ends after a complete facet without 'endsolid' (accepted; truncated?)");
  // Without a trailing newline too; a facet cut short is still refused.
  EXPECT_EQ(parse_stl(cut.substr(0, cut.size() - 1), "cut.stl").F.rows(), 2);
  EXPECT_EQ(stl_error(cut.substr(0, cut.size() - 9)), "bad.stl:15: the file ends after 'endloop' (truncated?)");
}

TEST(Stl, WriterRefusesWhatStlCannotHold) {
  EXPECT_THROW(format_stl(mnk::test::grid(1), Encoding::BinaryBE), InvalidInputError);
  TriMesh big = mnk::test::grid(1);
  big.V(0, 0) = 1e300;  // beyond float32
  EXPECT_THROW(format_stl(big, Encoding::BinaryLE), InvalidInputError);
  EXPECT_NO_THROW(format_stl(big, Encoding::Ascii));
}

TEST(Stl, MultipleSolidsAndUppercaseKeywords) {
  const std::string one = "SOLID a\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\n"
                          "ENDLOOP\nENDFACET\nENDSOLID a\n";
  const TriMesh m = parse_stl(one + "solid b\nendsolid b\n" + one, "multi.stl");
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.vertex_count(), 3u);
}

}  // namespace
}  // namespace mnk::io
