// Helpers shared by the mesh-format tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <string_view>

#include "core/error.h"
#include "io/mesh_io.h"
#include "support/test_data.h"

namespace mnk::io::test {

// The message of the ParseError that parsing `bytes` as `format` throws, or "no error".
inline std::string parse_error(std::string_view bytes, Format format, std::string_view name) {
  try {
    parse_mesh(bytes, format, name);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

// A closed mesh whose coordinates need all 17 significant digits, plus a subnormal, a tiny, a
// huge and a negative-zero coordinate, so that only an exact writer round-trips it.
inline TriMesh awkward_mesh() {
  TriMesh m = mnk::test::icosphere(2, 0.123456789);
  m.V(3, 1) = 1e-300;
  m.V(4, 2) = -0.1;
  m.V(5, 0) = 5e-324;
  m.V(6, 1) = 1.7976931348623157e300;
  m.V(7, 2) = -0.0;
  return m;
}

// Same triangles at the same positions, allowing the vertices to be renumbered (STL welds
// corners and numbers vertices in order of first appearance).
inline void expect_same_corner_positions(const TriMesh& a, const TriMesh& b, double tolerance = 0.0) {
  ASSERT_EQ(a.face_count(), b.face_count());
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  double worst = 0;
  for (Eigen::Index f = 0; f < a.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, (a.V.row(a.F(f, k)) - b.V.row(b.F(f, k))).cwiseAbs().maxCoeff());
  EXPECT_LE(worst, tolerance);
}

}  // namespace mnk::io::test
