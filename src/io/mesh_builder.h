// Collects vertices and polygons while a reader scans a file, and turns them into a TriMesh.
// Polygons become triangle fans from their first corner, (0,1,2), (0,2,3), ..., in every format.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::io {

class MeshBuilder {
 public:
  // Capacity hints; callers pass counts they have already checked against the file size.
  void reserve(std::size_t vertices, std::size_t triangles);

  // Returns the new vertex's index. The caller has checked that x, y, z are finite.
  int32_t add_vertex(double x, double y, double z);

  // Adds the fan of an n-corner polygon (n >= 3, every index in [0, vertex_count())) and
  // returns the number of triangles added.
  std::size_t add_polygon(const int32_t* corners, std::size_t n);
  void add_triangle(int32_t a, int32_t b, int32_t c);

  std::size_t vertex_count() const { return coords_.size() / 3; }
  std::size_t triangle_count() const { return corners_.size() / 3; }

  // Whether `extra` more vertices/triangles stay within the int32 index range.
  bool vertices_fit(std::size_t extra = 1) const;
  bool triangles_fit(std::size_t extra = 1) const;

  TriMesh build() const;

 private:
  std::vector<double> coords_;
  std::vector<int32_t> corners_;
};

// Appends one "x y z" line per vertex (exact round trip), then "3 a b c" per triangle: the body
// shared by the ASCII OFF and PLY writers.
void append_ascii_vertices_and_triangles(std::string& out, const TriMesh& mesh);

}  // namespace mnk::io
