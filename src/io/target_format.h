// MakeHuman .target files (CC0 data): '#' comment lines, then lines "index dx dy dz" giving a
// sparse offset of base-mesh vertices (0-based indices, decimetres).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::io {

struct MorphTarget {
  std::vector<int32_t> index;  // #K affected vertices, strictly increasing
  MatrixX3d delta;             // #K by 3 offsets, in the file's units (decimetres)
};

// ParseError with the line number on malformed lines, a duplicated or negative index, or an
// index >= vertex_limit (pass the base mesh's vertex count).
MorphTarget parse_target(std::string_view bytes, std::string_view name, int64_t vertex_limit);
MorphTarget read_target(const std::string& path, int64_t vertex_limit);

}  // namespace mnk::io
