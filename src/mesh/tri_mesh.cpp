#include "mesh/tri_mesh.h"

#include <cmath>

#include "core/error.h"

namespace mnk {

void check_indices_and_finite(const TriMesh& mesh) {
  const auto n = static_cast<int64_t>(mesh.V.rows());
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.V(v, k)))
        throw InvalidInputError("vertex " + std::to_string(v) + " has a non-finite coordinate");
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= n)
        throw InvalidInputError("face " + std::to_string(f) + " uses vertex index " +
                                std::to_string(mesh.F(f, k)) + ", outside [0, " +
                                std::to_string(n) + ")");
  if (!mesh.face_labels.empty()) {
    if (mesh.face_labels.size() != mesh.face_count())
      throw InvalidInputError("face_labels has " + std::to_string(mesh.face_labels.size()) +
                              " entries for " + std::to_string(mesh.face_count()) + " faces");
    const auto nl = static_cast<int32_t>(mesh.label_names.size());
    for (std::size_t f = 0; f < mesh.face_labels.size(); ++f)
      if (mesh.face_labels[f] < -1 || mesh.face_labels[f] >= nl)
        throw InvalidInputError("face " + std::to_string(f) + " has label index " +
                                std::to_string(mesh.face_labels[f]) + " outside the label list");
  }
}

TriMesh extract_label(const TriMesh& mesh, const std::string& label) {
  int32_t wanted = -1;
  for (std::size_t i = 0; i < mesh.label_names.size(); ++i)
    if (mesh.label_names[i] == label) wanted = static_cast<int32_t>(i);
  if (wanted < 0 || mesh.face_labels.empty())
    throw NotFoundError("the mesh has no face group named '" + label + "'");

  std::vector<int32_t> new_index(mesh.vertex_count(), -1);
  std::size_t kept_faces = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    if (mesh.face_labels[f] == wanted) {
      ++kept_faces;
      for (int k = 0; k < 3; ++k) new_index[mesh.F(f, k)] = 0;
    }
  int32_t next = 0;
  for (auto& idx : new_index)
    if (idx == 0) idx = next++;

  TriMesh out;
  out.V.resize(next, 3);
  for (std::size_t v = 0; v < new_index.size(); ++v)
    if (new_index[v] >= 0) out.V.row(new_index[v]) = mesh.V.row(v);
  out.F.resize(static_cast<Eigen::Index>(kept_faces), 3);
  Eigen::Index row = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    if (mesh.face_labels[f] == wanted) {
      for (int k = 0; k < 3; ++k) out.F(row, k) = new_index[mesh.F(f, k)];
      ++row;
    }
  out.label_names = {label};
  out.face_labels.assign(kept_faces, 0);
  return out;
}

}  // namespace mnk
