// STL, ASCII and binary. STL stores every triangle's corners separately; the reader welds corners
// at exactly equal positions (-0 equals +0) into one vertex, numbered in order of first
// appearance, so a closed surface comes back closed. Vertices used by no face, and face labels,
// cannot be stored.
//
// Binary STL stores float32 coordinates: writing rounds each double to the nearest float, so its
// round trip is exact only for meshes whose coordinates are float-representable (and distinct as
// floats). ASCII STL is written with shortest round-trip doubles, so its round trip is exact.
// A file is binary when its size is 84 + 50 * (the triangle count at byte 80), even if its
// header starts with "solid", as some exporters write.
#pragma once

#include <string>
#include <string_view>

#include "io/mesh_io.h"
#include "mesh/tri_mesh.h"

namespace mnk::io {

// An ASCII file that ends after a complete facet without "endsolid" is read, with a warning
// added to `warnings` (when given).
TriMesh parse_stl(std::string_view bytes, std::string_view name, ReadWarnings* warnings = nullptr);
// encoding: Ascii or BinaryLE (Default means BinaryLE). BinaryBE is InvalidInputError.
std::string format_stl(const TriMesh& mesh, Encoding encoding);

}  // namespace mnk::io
