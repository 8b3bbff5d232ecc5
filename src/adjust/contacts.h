// Places where a body touches itself: pairs of vertices that lie close together but on surfaces
// facing each other (toes side by side, closed lips and eyelids, nostrils, a thigh against the
// other). A smooth displacement that differs across such a gap pushes one surface through the
// other, so the deformation basis glues each pair (deformation_basis.h).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::adjust {

// Pairs (u, v), u < v, with |x_u - x_v| <= radius (mm) and vertex normals n_u . n_v <=
// max_normal_dot (facing each other). Sorted.
std::vector<std::pair<int32_t, int32_t>> contact_pairs(const TriMesh& mesh, double radius, double max_normal_dot);

}  // namespace mnk::adjust
