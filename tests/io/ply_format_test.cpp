#include "io/ply_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/binary_io.h"
#include "io/io_test_support.h"

namespace mnk::io {
namespace {

using test::awkward_mesh;
using test::parse_error;

std::string ply_error(std::string_view bytes) { return parse_error(bytes, Format::Ply, "bad.ply"); }

TEST(Ply, AsciiFindsXyzAmongOtherPropertiesAndSkipsOtherElements) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment properties in an unusual order\n"
      "element vertex 4\nproperty float nx\nproperty list uchar float extra\nproperty double z\n"
      "property uchar red\nproperty float x\nproperty int y\n"
      "element face 1\nproperty uchar flags\nproperty list uchar uint vertex_index\nproperty list int float uv\n"
      "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
      "end_header\n"
      "0.5 2 7 8 0 255 0 0\n"
      "0.5 0 0 255 1 0\n"
      "0.5 1 9 0 1 1.5 1\n"
      "0.5 0 0 0 0 1\n"
      "3 4 0 1 2 3 2 0.1 0.2\n"
      "0 1\n1 2\n";
  const TriMesh m = parse_ply(text, "props.ply");
  ASSERT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.V.row(0), Eigen::RowVector3d(0, 0, 0));
  EXPECT_EQ(m.V.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(m.V.row(2), Eigen::RowVector3d(1.5, 1, 0));
  EXPECT_EQ(m.V.row(3), Eigen::RowVector3d(0, 1, 0));
  // The quad is a fan from its first corner, as in OBJ.
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
}

// A binary file using every scalar type and alias, with the faces before the vertices and an
// element after them.
std::string binary_with_every_type(bool big) {
  std::string b =
      std::string("ply\r\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\r\n"
      "element face 1\nproperty list int8 uint16 vertex_indices\nproperty double quality\n"
      "element vertex 3\nproperty char a\nproperty uchar b\nproperty short c\nproperty ushort d\n"
      "property int e\nproperty uint f\nproperty float x\nproperty float64 y\nproperty int16 z\n"
      "property list uint32 float32 extra\n"
      "element material 1\nproperty list uint8 int32 ids\nproperty uint8 flag\n"
      "end_header\n";
  append_value<int8_t>(b, 3, big);
  for (uint16_t i : {2, 1, 0}) append_value<uint16_t>(b, i, big);
  append_value<double>(b, 0.25, big);
  for (int v = 0; v < 3; ++v) {
    append_value<int8_t>(b, -1, big);
    append_value<uint8_t>(b, 200, big);
    append_value<int16_t>(b, -300, big);
    append_value<uint16_t>(b, 60000, big);
    append_value<int32_t>(b, -70000, big);
    append_value<uint32_t>(b, 4000000000u, big);
    append_value<float>(b, 0.5f * static_cast<float>(v), big);
    append_value<double>(b, 0.1 * v, big);
    append_value<int16_t>(b, static_cast<int16_t>(-v), big);
    append_value<uint32_t>(b, static_cast<uint32_t>(v), big);
    for (int k = 0; k < v; ++k) append_value<float>(b, 9.0f, big);
  }
  append_value<uint8_t>(b, 2, big);
  append_value<int32_t>(b, 7, big);
  append_value<int32_t>(b, 8, big);
  append_value<uint8_t>(b, 1, big);
  return b;
}

TEST(Ply, BinaryBothEndiansWithEveryScalarType) {
  for (bool big : {false, true}) {
    SCOPED_TRACE(big ? "big endian" : "little endian");
    const TriMesh m = parse_ply(binary_with_every_type(big), "types.ply");
    ASSERT_EQ(m.vertex_count(), 3u);
    for (int v = 0; v < 3; ++v) EXPECT_EQ(m.V.row(v), Eigen::RowVector3d(0.5 * v, 0.1 * v, -v));
    ASSERT_EQ(m.face_count(), 1u);
    EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(2, 1, 0));
  }
}

TEST(Ply, RoundTripIsExactInEveryEncoding) {
  const TriMesh m = awkward_mesh();
  for (Encoding e : {Encoding::Ascii, Encoding::BinaryLE, Encoding::BinaryBE}) {
    SCOPED_TRACE(static_cast<int>(e));
    const std::string bytes = format_ply(m, e);
    const TriMesh back = parse_ply(bytes, "roundtrip.ply");
    EXPECT_EQ(back.V, m.V);
    EXPECT_EQ(back.F, m.F);
    EXPECT_EQ(std::signbit(back.V(7, 2)), true);  // -0 stays -0
  }
  EXPECT_NE(format_ply(m, Encoding::BinaryBE).find("format binary_big_endian 1.0\n"), std::string::npos);
  EXPECT_NE(format_ply(m, Encoding::Ascii).find("format ascii 1.0\n"), std::string::npos);
}

TEST(Ply, EmptyMeshRoundTrips) {
  const TriMesh back = parse_ply(format_ply(TriMesh{}, Encoding::BinaryLE), "empty.ply");
  EXPECT_EQ(back.vertex_count(), 0u);
  EXPECT_EQ(back.face_count(), 0u);
}

const char* kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(Ply, AsciiErrorsNameTheLine) {
  const std::string h = kAsciiHeader;  // 9 header lines: the body starts on line 10
  EXPECT_EQ(ply_error(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
            "bad.ply:13: face 0 uses vertex index 3, outside [0, 3)");
  EXPECT_EQ(ply_error(h + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), "bad.ply:11: vertex 1 has a non-finite coordinate");
  EXPECT_EQ(ply_error(h + "0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"), "bad.ply:11: vertex 1 has a non-finite coordinate");
  EXPECT_EQ(ply_error(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1"), "bad.ply:13: the file ends inside 'face' 0 of 1 (truncated?)");
  EXPECT_EQ(ply_error(h + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), "bad.ply:13: face 0 has 2 corners, needs at least 3");
  EXPECT_EQ(ply_error(h + "0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n"), "bad.ply:13: '256' is not a valid uchar in 'face' 0 of 1");
  EXPECT_EQ(ply_error(h + "0 0 0\n1 0 0\n0 1 x\n3 0 1 2\n"), "bad.ply:12: 'x' is not a number in 'vertex' 2 of 3");
  // More data than the counts say is a wrong count, not something to ignore.
  EXPECT_EQ(ply_error(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
            "bad.ply:14: unexpected data after the last element the header announces");
}

TEST(Ply, HeaderErrors) {
  EXPECT_EQ(ply_error("PLY\n"), "bad.ply:1: not a PLY file: the first line is not 'ply'");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\n"),
            "bad.ply:3: the header has no 'end_header' line (truncated?)");
  EXPECT_EQ(ply_error("ply\nformat binary_middle_endian 1.0\nend_header\n"),
            "bad.ply:2: unknown PLY format 'binary_middle_endian'");
  EXPECT_EQ(ply_error("ply\nformat ascii 2.0\nend_header\n"),
            "bad.ply:2: unsupported PLY version '2.0' (only 1.0 exists)");
  EXPECT_EQ(ply_error("ply\nelement vertex 0\nend_header\n"), "bad.ply:1: the header has no 'format' line");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nend_header\n"),
            "bad.ply:3: the vertex element has no 'z' property");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty list float int x\nend_header\n"),
            "bad.ply:4: list count type 'float' is not an integer type");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty half x\nend_header\n"),
            "bad.ply:4: unknown property type 'half'");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
            "bad.ply:3: a property before any element");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"),
            "bad.ply: the PLY header declares no 'vertex' element");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 0\nproperty list uchar float vertex_indices\nend_header\n"),
            "bad.ply:7: face property 'vertex_indices' has non-integer indices");
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nformat ascii 1.0\nend_header\n"), "bad.ply:3: a second 'format' line");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\n" + xyz + "element vertex 0\n" + xyz + "end_header\n"),
            "bad.ply:7: a second 'vertex' element");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\n" + xyz + "property double x\nend_header\n"),
            "bad.ply:3: vertex property 'x' is declared twice");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty list uchar float x\nend_header\n"),
            "bad.ply:3: vertex property 'x' is a list, not a number");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\n" + xyz +
                      "element face 0\nproperty int vertex_indices\nend_header\n"),
            "bad.ply:7: face property 'vertex_indices' is not a list");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\n" + xyz + "element face 0\nelement face 0\nend_header\n"),
            "bad.ply:8: a second 'face' element");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\n" + xyz + "element face 1\nproperty int flags\nend_header\n7\n"),
            "bad.ply:7: the face element has no 'vertex_indices' list");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0 extra\nend_header\n"), "bad.ply:2: unexpected text at the end of the line");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelephant vertex 0\nend_header\n"),
            "bad.ply:3: unexpected header line starting with 'elephant'");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"),
            "bad.ply:3: expected 'element NAME COUNT' with a count >= 0");
}

TEST(Ply, HugeCountsAreRefusedBeforeAllocating) {
  // 10^12 vertices of 3 doubles would need 24 TB; the check must come before any reservation.
  EXPECT_EQ(ply_error("ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty double x\n"
                      "property double y\nproperty double z\nend_header\n0123456789"),
            "bad.ply:3: the header announces 1000000000000 'vertex' elements of at least 24 bytes each, but only "
            "10 bytes follow the header");
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
                      "property float z\nend_header\n0 0 0\n"),
            "bad.ply:3: the header announces 1000000000000 'vertex' elements of at least 6 bytes each, but only "
            "6 bytes follow the header");
  // The sum over elements counts, and saturates instead of overflowing.
  EXPECT_EQ(ply_error("ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty double x\n"
                      "property double y\nproperty double z\nelement junk 9223372036854775807\n"
                      "property double w\nend_header\n"),
            "bad.ply:7: the header announces 9223372036854775807 'junk' elements of at least 8 bytes each, but only "
            "0 bytes follow the header");
  // Elements without properties hold no bytes and are skipped without a loop over their count.
  const TriMesh m = parse_ply("ply\nformat ascii 1.0\nelement nothing 1000000000000000\nelement vertex 1\n"
                              "property float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n",
                              "empty-elements.ply");
  EXPECT_EQ(m.vertex_count(), 1u);
}

TEST(Ply, BinaryErrorsNameTheByteOffset) {
  TriMesh tri;
  tri.V.resize(3, 3);
  tri.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  tri.F.resize(1, 3);
  tri.F << 0, 1, 2;
  const std::string good = format_ply(tri, Encoding::BinaryLE);
  const std::size_t body = good.find("end_header\n") + 11;
  ASSERT_EQ(good.size(), body + 3 * 24 + 13);

  // Truncated inside the face's corner list, or so early that the header's counts cannot fit.
  EXPECT_EQ(ply_error(good.substr(0, good.size() - 1)),
            "bad.ply: byte " + std::to_string(body + 73) +
                ": a list of 3 int values in 'face' 0 of 1 runs past the end of the file (11 bytes left)");
  EXPECT_EQ(ply_error(good.substr(0, body + 50)),
            "bad.ply:4: the header announces 3 'vertex' elements of at least 24 bytes each, but only 50 bytes follow "
            "the header");
  // An index out of range, at its offset.
  std::string bad = good;
  bad.replace(body + 72 + 9, 4, std::string("\x07\x00\x00\x00", 4));
  EXPECT_EQ(ply_error(bad), "bad.ply: byte " + std::to_string(body + 72 + 9) +
                                ": face 0 uses vertex index 7, outside [0, 3)");
  // A NaN coordinate.
  bad = good;
  std::string nan;
  append_value<double>(nan, std::numeric_limits<double>::quiet_NaN(), false);
  bad.replace(body + 24 + 8, 8, nan);
  EXPECT_EQ(ply_error(bad), "bad.ply: byte " + std::to_string(body + 32) + ": vertex 1 has a non-finite coordinate");
  // A list count larger than what is left.
  bad = good;
  bad[body + 72] = static_cast<char>(200);
  EXPECT_EQ(ply_error(bad), "bad.ply: byte " + std::to_string(body + 73) +
                                ": a list of 200 int values in 'face' 0 of 1 runs past the end of the file (12 bytes left)");
  // Trailing bytes other than one line break mean the counts are wrong.
  EXPECT_EQ(ply_error(good + "\n\n"), "bad.ply: byte " + std::to_string(good.size()) +
                                        ": unexpected data after the last element the header announces");
  EXPECT_EQ(ply_error(good + "x"), "bad.ply: byte " + std::to_string(good.size()) +
                                       ": unexpected data after the last element the header announces");
}

// Many writers end a binary PLY with a newline after the last element; other readers take it.
TEST(Ply, BinaryFollowedByOneLineBreakIsRead) {
  TriMesh tri;
  tri.V.resize(3, 3);
  tri.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  tri.F.resize(1, 3);
  tri.F << 0, 1, 2;
  for (Encoding e : {Encoding::BinaryLE, Encoding::BinaryBE}) {
    const std::string good = format_ply(tri, e);
    for (const char* end : {"\n", "\r\n"}) {
      const TriMesh m = parse_ply(good + end, "newline.ply");
      EXPECT_EQ(m.V, tri.V);
      EXPECT_EQ(m.F, tri.F);
    }
  }
}

TEST(Ply, NegativeListLengthIsAnError) {
  std::string b = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty list char int junk\n"
                  "property float x\nproperty float y\nproperty float z\nend_header\n";
  const std::size_t body = b.size();
  append_value<int8_t>(b, -2, true);
  for (int k = 0; k < 3; ++k) append_value<float>(b, 1.0f, true);
  EXPECT_EQ(ply_error(b), "bad.ply: byte " + std::to_string(body) + ": negative list length -2 in 'vertex' 0 of 1");
}

}  // namespace
}  // namespace mnk::io
