// Stanford PLY: ASCII, binary_little_endian and binary_big_endian. The reader finds x, y, z by
// name among any vertex properties (any scalar type), reads the face list "vertex_indices" (or
// "vertex_index") with any integer count and index types, triangulates polygons as fans and
// skips every other property and element with its declared size. The writer stores double
// coordinates and int32 indices, so a round trip is exact. Face labels are not stored.
#pragma once

#include <string>
#include <string_view>

#include "io/mesh_io.h"
#include "mesh/tri_mesh.h"

namespace mnk::io {

TriMesh parse_ply(std::string_view bytes, std::string_view name);
// encoding: Ascii, BinaryLE or BinaryBE (Default means BinaryLE).
std::string format_ply(const TriMesh& mesh, Encoding encoding);

}  // namespace mnk::io
