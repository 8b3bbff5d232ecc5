#include "tetra/tetgen_files.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace mnk::tetra {
namespace {

TetMesh unit_tet() {
  TetMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.T.resize(1, 4);
  m.T << 0, 1, 2, 3;
  m.boundary.resize(4, 3);
  m.boundary << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

TEST(TetgenFiles, UnitTetHasVolumeOneSixth) { EXPECT_DOUBLE_EQ(total_volume(unit_tet()), 1.0 / 6.0); }

TEST(TetgenFiles, WrittenFilesReadBackExactly) {
  TetMesh m = unit_tet();
  m.V(1, 0) = 0.1 + 0.2;  // not a short decimal: must still round-trip
  const std::string base = ::testing::TempDir() + "tetgen-files-roundtrip";
  write_tetgen(m, base);
  const TetMesh r = read_tetgen(base);
  EXPECT_EQ(r.V, m.V);
  EXPECT_EQ(r.T, m.T);
  EXPECT_EQ(r.boundary, m.boundary);
}

TEST(TetgenFiles, OneBasedFilesWithCommentsAndMarkersAreRead) {
  int first = -1;
  const MatrixX3d V = parse_node("# nodes\n4 3 0 1\n1 0 0 0 1\n2 1 0 0 1\n3 0 1 0 1\n4 0 0 1 1 # last\n", "n", first);
  EXPECT_EQ(first, 1);
  EXPECT_EQ(V.rows(), 4);
  const MatrixX4i T = parse_ele("1 4 0\n\n1 1 2 3 4\n", "e", first);
  EXPECT_EQ(T(0, 3), 3);
}

TEST(TetgenFiles, ReadingOrientsTetsPositively) {
  TetMesh m = unit_tet();
  std::swap(m.T(0, 1), m.T(0, 2));  // negative as written
  const std::string base = ::testing::TempDir() + "tetgen-files-orient";
  write_tetgen(m, base);
  EXPECT_GT(tet_signed_volume6(read_tetgen(base), 0), 0);
}

TEST(TetgenFiles, MalformedFilesNameTheLine) {
  int first = 0;
  try {
    parse_node("2 3 0 0\n0 0 0 0\n1 0 x 0\n", "bad.node", first);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.node:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_node("1000000000 3 0 0\n0 0 0 0\n", "huge.node", first), ParseError);
  EXPECT_THROW(parse_node("2 3 0 0\n0 0 0 0\n", "short.node", first), ParseError);
  EXPECT_THROW(parse_ele("1 10 0\n0 0 1 2 3 4 5 6 7 8 9\n", "quadratic.ele", 0), ParseError);
  EXPECT_THROW(parse_ele("1 4 0\n0 0 1 2\n", "short.ele", 0), ParseError);
}

TEST(TetgenFiles, VtkHasPointsCellsAndTetraTypes) {
  const std::string vtk = format_vtk(unit_tet());
  EXPECT_NE(vtk.find("DATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"), std::string::npos);
  EXPECT_NE(vtk.find("CELLS 1 5\n4 0 1 2 3\n"), std::string::npos);
  EXPECT_NE(vtk.find("CELL_TYPES 1\n10\n"), std::string::npos);
}

TEST(TetgenFiles, SmeshListsNodesAndFacets) {
  TriMesh t;
  t.V = unit_tet().V;
  t.F = unit_tet().boundary;
  const std::string s = format_smesh(t);
  EXPECT_NE(s.find("\n4 3 0 0\n0 0 0 0\n"), std::string::npos);
  EXPECT_NE(s.find("\n4 0\n3 0 2 1\n"), std::string::npos);
  EXPECT_EQ(s.substr(s.size() - 4), "0\n0\n");
}

}  // namespace
}  // namespace mnk::tetra
