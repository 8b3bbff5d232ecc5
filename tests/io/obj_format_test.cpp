#include "io/obj_format.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "io/mesh_io.h"
#include "mesh/validate.h"
#include "support/test_data.h"

namespace mnk::io {
namespace {

TEST(Obj, PolygonsTriangulatedAsFans) {
  const TriMesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "quad");
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_TRUE(m.face_labels.empty());
}

TEST(Obj, CornerFormsAndNegativeIndices) {
  const TriMesh m = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
      "f 1/1 2/2 3/3\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/3/1\nf -3 -2 -1\n",
      "forms");
  ASSERT_EQ(m.face_count(), 4u);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(m.F.row(f), Eigen::RowVector3i(0, 1, 2));
}

TEST(Obj, GroupsBecomeLabels) {
  const TriMesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\ng body\nf 2 4 3\ng eyes\nf 1 2 4\ng body\nf 1 3 4\n", "g");
  ASSERT_EQ(m.label_names, (std::vector<std::string>{"body", "eyes"}));
  EXPECT_EQ(m.face_labels, (std::vector<int32_t>{-1, 0, 1, 0}));
  const TriMesh body = extract_label(m, "body");
  EXPECT_EQ(body.face_count(), 2u);
}

TEST(Obj, RoundTripIsExact) {
  TriMesh m = test::icosphere(2, 0.123456789);
  m.V(3, 1) = 1e-300;
  m.V(4, 2) = -0.1;
  m.label_names = {"a", "b"};
  m.face_labels.assign(m.face_count(), 0);
  for (std::size_t f = 0; f < m.face_count(); f += 3) m.face_labels[f] = 1;
  m.face_labels[1] = -1;
  const TriMesh back = parse_obj(format_obj(m), "roundtrip");
  EXPECT_EQ(back.V, m.V);
  EXPECT_EQ(back.F, m.F);
  EXPECT_EQ(back.face_labels, m.face_labels);
  EXPECT_EQ(back.label_names, m.label_names);
}

TEST(Obj, GroupsWithoutFacesAndUnnamedGroupsRoundTrip) {
  // Found by the fuzzer: a group with no faces was lost on writing.
  const TriMesh empty_group = parse_obj("v 0 0 0\ng lonely\n", "g");
  EXPECT_EQ(empty_group.label_names, std::vector<std::string>{"lonely"});
  EXPECT_EQ(parse_obj(format_obj(empty_group), "again").label_names, empty_group.label_names);
  // Only unnamed groups: no labels at all, as without any group.
  const TriMesh unnamed = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\ng\nf 1 2 3\n", "g");
  EXPECT_TRUE(unnamed.face_labels.empty());
  EXPECT_TRUE(unnamed.label_names.empty());
  // Faces before the first group and after an empty "g" stay unlabelled through a round trip.
  const TriMesh mixed = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng a\nf 1 2 3\ng\nf 1 2 3\ng b\n", "g");
  EXPECT_EQ(mixed.face_labels, (std::vector<int32_t>{-1, 0, -1}));
  const TriMesh back = parse_obj(format_obj(mixed), "again");
  EXPECT_EQ(back.face_labels, mixed.face_labels);
  EXPECT_EQ(back.label_names, mixed.label_names);
}

TEST(Obj, LabelsThatAreNoGroupNamesAreRefused) {
  TriMesh m = test::grid(1);
  m.label_names = {"left arm"};
  m.face_labels.assign(m.face_count(), 0);
  EXPECT_THROW(format_obj(m), InvalidInputError);
  m.label_names = {""};
  EXPECT_THROW(format_obj(m), InvalidInputError);
}

TEST(Obj, MalformedInputNamesTheLine) {
  auto message = [](const std::string& text) {
    try {
      parse_obj(text, "bad.obj");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("v 0 0 0\nv 1 0\n"), "bad.obj:2: vertex has fewer than 3 coordinates");
  // No header can say "no vertices on purpose": an empty file is a lost one, not a mesh.
  EXPECT_EQ(message(""), "bad.obj:1: the file is empty (0 bytes)");
  EXPECT_EQ(message("# only a comment\n\n"), "bad.obj:1: the file defines no vertices (empty?)");
  EXPECT_NE(message("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").find("bad.obj:4: vertex index 4 is out of range"),
            std::string::npos);
  EXPECT_NE(message("v 0 0 nan\n").find("bad.obj:1:"), std::string::npos);
  EXPECT_NE(message("v 0 0 0\nv 1 0 0\nf 1 2\n").find("needs at least 3"), std::string::npos);
  EXPECT_NE(message("v 0 0 0\nf 1 0 1\n").find("out of range"), std::string::npos);
  EXPECT_NE(message("v 0 0 x\n").find("'x' is not a number"), std::string::npos);
  EXPECT_EQ(message("v 0 inf 0\n"), "bad.obj:1: vertex coordinate is not finite");
  EXPECT_EQ(message("v 0 1e400 0\n"), "bad.obj:1: '1e400' is not a number");
  EXPECT_EQ(message("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n"),
            "bad.obj:4: face corner '99999999999999999999' has no valid vertex index");
  EXPECT_EQ(message("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n"),
            "bad.obj:4: vertex index -9223372036854775808 is out of range (3 defined so far)");
  EXPECT_EQ(message("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n"),
            "bad.obj:5: texture coordinate index 2 is out of range (1 defined so far)");
}

TEST(Obj, MakeHumanBodyGroupIsClosedGenusZero) {
  const std::string path = test::makehuman_base_obj();
  if (!std::ifstream(path)) GTEST_SKIP() << "no shared data at " << path;
  ReadOptions o;
  o.group = "body";
  const TriMesh body = read_mesh(path, o);
  EXPECT_EQ(body.vertex_count(), 13380u);
  EXPECT_EQ(body.face_count(), 2u * 13378u);
  const MeshReport r = validate_mesh(body);
  EXPECT_TRUE(r.is_watertight);
  EXPECT_EQ(r.genus, 0);
}

TEST(MeshIo, FormatFromPath) {
  EXPECT_EQ(format_from_path("a/b.OBJ"), Format::Obj);
  EXPECT_EQ(format_from_path("x.ply"), Format::Ply);
  EXPECT_THROW(format_from_path("dir.v2/file"), FormatError);
  EXPECT_THROW(format_from_path("x.dae"), FormatError);
}

TEST(MeshIo, MissingFileIsIoError) {
  EXPECT_THROW(read_mesh("/nonexistent/x.obj"), IoError);
}

}  // namespace
}  // namespace mnk::io
