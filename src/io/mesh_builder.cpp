#include "io/mesh_builder.h"

#include "io/read_errors.h"
#include "io/text_scan.h"

namespace mnk::io {

void MeshBuilder::reserve(std::size_t vertices, std::size_t triangles) {
  coords_.reserve(vertices * 3);
  corners_.reserve(triangles * 3);
}

int32_t MeshBuilder::add_vertex(double x, double y, double z) {
  const auto index = static_cast<int32_t>(vertex_count());
  coords_.push_back(x);
  coords_.push_back(y);
  coords_.push_back(z);
  return index;
}

void MeshBuilder::add_triangle(int32_t a, int32_t b, int32_t c) {
  corners_.push_back(a);
  corners_.push_back(b);
  corners_.push_back(c);
}

std::size_t MeshBuilder::add_polygon(const int32_t* corners, std::size_t n) {
  for (std::size_t k = 1; k + 1 < n; ++k) add_triangle(corners[0], corners[k], corners[k + 1]);
  return n >= 3 ? n - 2 : 0;
}

bool MeshBuilder::vertices_fit(std::size_t extra) const {
  return vertex_count() <= kMaxMeshElements && extra <= kMaxMeshElements - vertex_count();
}

bool MeshBuilder::triangles_fit(std::size_t extra) const {
  return triangle_count() <= kMaxMeshElements && extra <= kMaxMeshElements - triangle_count();
}

TriMesh MeshBuilder::build() const {
  TriMesh mesh;
  mesh.V = Eigen::Map<const MatrixX3d>(coords_.data(), static_cast<Eigen::Index>(vertex_count()), 3);
  mesh.F = Eigen::Map<const MatrixX3i>(corners_.data(), static_cast<Eigen::Index>(triangle_count()), 3);
  return mesh;
}

void append_ascii_vertices_and_triangles(std::string& out, const TriMesh& mesh) {
  out.reserve(out.size() + mesh.vertex_count() * 64 + mesh.face_count() * 24);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out += format_double(mesh.V(v, 0)) + ' ' + format_double(mesh.V(v, 1)) + ' ' + format_double(mesh.V(v, 2)) + '\n';
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    out += "3 " + std::to_string(mesh.F(f, 0)) + ' ' + std::to_string(mesh.F(f, 1)) + ' ' +
           std::to_string(mesh.F(f, 2)) + '\n';
}

}  // namespace mnk::io
