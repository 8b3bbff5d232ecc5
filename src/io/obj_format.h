// Wavefront OBJ: v, f (v, v/vt, v//vn, v/vt/vn, negative = relative), g/o groups as face labels.
#pragma once

#include <string>
#include <string_view>

#include "mesh/tri_mesh.h"

namespace mnk::io {

TriMesh parse_obj(std::string_view bytes, std::string_view name);
std::string format_obj(const TriMesh& mesh);

}  // namespace mnk::io
