// The indexed triangle mesh every capability works on.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace mnk {

// Row-major so that the C API copies rows straight into caller buffers.
using MatrixX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatrixX3i = Eigen::Matrix<int32_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct TriMesh {
  MatrixX3d V;                          // #V by 3 vertex positions
  MatrixX3i F;                          // #F by 3 corner indices, counter-clockwise = outward
  std::vector<int32_t> face_labels;     // empty, or #F entries indexing label_names (-1: none)
  std::vector<std::string> label_names; // distinct labels (OBJ groups), in order of appearance

  std::size_t vertex_count() const { return static_cast<std::size_t>(V.rows()); }
  std::size_t face_count() const { return static_cast<std::size_t>(F.rows()); }
};

// Throws InvalidInputError when a corner index is out of range or a coordinate is not finite,
// or when face_labels has the wrong length or an index outside label_names.
void check_indices_and_finite(const TriMesh& mesh);

// The sub-mesh made of the faces labelled `label`, with the vertices they use renumbered in
// increasing order of their old index. Throws NotFoundError when no face has that label.
TriMesh extract_label(const TriMesh& mesh, const std::string& label);

}  // namespace mnk
