#include "mesh/tri_mesh.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_data.h"

namespace mnk {
namespace {

TEST(TriMesh, ExtractLabelRenumbersInOrder) {
  TriMesh m = test::grid(2);  // 9 vertices, 8 faces
  m.label_names = {"left", "right"};
  m.face_labels.assign(8, 0);
  for (int f = 4; f < 8; ++f) m.face_labels[f] = 1;
  const TriMesh right = extract_label(m, "right");
  EXPECT_EQ(right.face_count(), 4u);
  EXPECT_EQ(right.vertex_count(), 6u);
  // The first kept vertex is old vertex 3 (row 1 of the grid).
  EXPECT_EQ(right.V.row(0), m.V.row(3));
  EXPECT_THROW(extract_label(m, "middle"), NotFoundError);
}

TEST(TriMesh, CheckIndicesAndFinite) {
  TriMesh m = test::grid(1);
  EXPECT_NO_THROW(check_indices_and_finite(m));
  m.F(0, 0) = 99;
  EXPECT_THROW(check_indices_and_finite(m), InvalidInputError);
  m = test::grid(1);
  m.V(0, 0) = INFINITY;
  EXPECT_THROW(check_indices_and_finite(m), InvalidInputError);
}

}  // namespace
}  // namespace mnk
