// Enclosed volume of a closed, outward-oriented triangle mesh by the divergence theorem:
// V = 1/6 sum over faces of a . (b x c). Exact for the polyhedron (no sampling).
#pragma once

#include "mesh/tri_mesh.h"

namespace mnk::measure {

// V #V by 3, F #F by 3. The caller checks closedness; an open mesh gives a number that
// depends on the origin, so Tape reports OpenMesh instead of calling this.
double enclosed_volume(const MatrixX3d& V, const MatrixX3i& F);

}  // namespace mnk::measure
