// Format dispatch, encodings, files on disk, and the MakeHuman body through every format.
#include "io/mesh_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "io/io_test_support.h"
#include "mesh/validate.h"

namespace mnk::io {
namespace {

using test::expect_same_corner_positions;

struct Case {
  Format format;
  Encoding encoding;
  const char* extension;
};

const Case kEveryFormat[] = {
    {Format::Obj, Encoding::Ascii, "obj"},    {Format::Ply, Encoding::Ascii, "ply"},
    {Format::Ply, Encoding::BinaryLE, "ply"}, {Format::Ply, Encoding::BinaryBE, "ply"},
    {Format::Stl, Encoding::Ascii, "stl"},    {Format::Stl, Encoding::BinaryLE, "stl"},
    {Format::Off, Encoding::Ascii, "off"},
};

std::string describe(const Case& c) {
  return std::string(c.extension) + " encoding " + std::to_string(static_cast<int>(c.encoding));
}

TEST(MeshIo, MeaninglessEncodingsAreInvalidInput) {
  const TriMesh m = mnk::test::grid(1);
  EXPECT_THROW(format_mesh(m, Format::Obj, Encoding::BinaryLE), InvalidInputError);
  EXPECT_THROW(format_mesh(m, Format::Obj, Encoding::BinaryBE), InvalidInputError);
  EXPECT_THROW(format_mesh(m, Format::Off, Encoding::BinaryLE), InvalidInputError);
  EXPECT_THROW(format_mesh(m, Format::Stl, Encoding::BinaryBE), InvalidInputError);
  EXPECT_THROW(format_mesh(m, Format::Auto, Encoding::Default), InvalidInputError);
  EXPECT_THROW(parse_mesh("", Format::Auto), InvalidInputError);
}

TEST(MeshIo, DefaultEncodings) {
  const TriMesh m = mnk::test::grid(1);
  EXPECT_NE(format_mesh(m, Format::Ply, Encoding::Default).find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_EQ(format_mesh(m, Format::Stl, Encoding::Default).size(), 84u + 50u * m.face_count());
  EXPECT_EQ(format_mesh(m, Format::Off, Encoding::Default), format_mesh(m, Format::Off, Encoding::Ascii));
  EXPECT_EQ(format_mesh(m, Format::Obj, Encoding::Default), format_mesh(m, Format::Obj, Encoding::Ascii));
}

TEST(MeshIo, WriterRefusesInvalidMeshes) {
  TriMesh m = mnk::test::grid(1);
  m.F(0, 0) = 99;
  EXPECT_THROW(format_mesh(m, Format::Ply, Encoding::Ascii), InvalidInputError);
}

TEST(MeshIo, FilesRoundTripByExtension) {
  const TriMesh m = mnk::test::torus(12, 8, 2.0, 0.5);
  for (const Case& c : kEveryFormat) {
    SCOPED_TRACE(describe(c));
    const std::string path = ::testing::TempDir() + "mnk_io_roundtrip." + c.extension;
    WriteOptions wo;
    wo.encoding = c.encoding;
    write_mesh(m, path, wo);
    const TriMesh back = read_mesh(path);
    if (c.format == Format::Stl) {
      expect_same_corner_positions(m, back, c.encoding == Encoding::Ascii ? 0.0 : 2e-7);  // float32 of |x| < 3
    } else {
      EXPECT_EQ(back.V, m.V);
      EXPECT_EQ(back.F, m.F);
    }
    std::remove(path.c_str());
  }
}

TEST(MeshIo, ParseErrorsCarryTheFileName) {
  const std::string path = ::testing::TempDir() + "mnk_io_bad.off";
  write_file_bytes(path, "OFF\n1 0 0\n0 0\n# long enough for the announced vertex\n");
  try {
    read_mesh(path);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: vertex 0 has fewer than 3 coordinates");
  }
  std::remove(path.c_str());
}

// The MakeHuman body (13,380 vertices) survives every format: exactly, except binary STL's float32.
TEST(MeshIo, MakeHumanBodyThroughEveryFormat) {
  const std::string path = mnk::test::makehuman_base_obj();
  if (!std::ifstream(path)) GTEST_SKIP() << "no shared data at " << path;
  ReadOptions o;
  o.group = "body";
  const TriMesh body = read_mesh(path, o);
  ASSERT_EQ(body.vertex_count(), 13380u);
  for (const Case& c : kEveryFormat) {
    SCOPED_TRACE(describe(c));
    const TriMesh back = parse_mesh(format_mesh(body, c.format, c.encoding), c.format, "body");
    if (c.format == Format::Stl) {
      // Welding renumbers vertices in order of first appearance; positions and count must hold.
      const double tolerance = c.encoding == Encoding::Ascii ? 0.0 : 2e-6;  // float32 of |x| < 20 dm
      expect_same_corner_positions(body, back, tolerance);
    } else {
      EXPECT_EQ(back.V, body.V);
      EXPECT_EQ(back.F, body.F);
    }
    if (c.format == Format::Obj) {
      EXPECT_EQ(back.face_labels, body.face_labels);
    }
    const MeshReport r = validate_mesh(back);
    EXPECT_TRUE(r.is_watertight);
    EXPECT_EQ(r.genus, 0);
  }
}

}  // namespace
}  // namespace mnk::io
