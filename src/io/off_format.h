// Object File Format (OFF): an optional "OFF" keyword (also COFF, NOFF, CNOFF, STOFF...: the
// extra per-vertex values are skipped), the counts "V F [E]", V lines "x y z ...", F lines
// "n i1 ... in [colour]"; '#' starts a comment. Polygons are triangulated as fans. Binary and
// 4-D/n-D variants are refused. Face labels are not stored.
#pragma once

#include <string>
#include <string_view>

#include "mesh/tri_mesh.h"

namespace mnk::io {

TriMesh parse_off(std::string_view bytes, std::string_view name);
std::string format_off(const TriMesh& mesh);

}  // namespace mnk::io
