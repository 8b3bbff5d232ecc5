// Removing the crossings a change introduced, locally. A smooth change of many targets at once
// can fold a thin feature where two surfaces lie a few millimetres apart on the input (eyelids,
// nostrils, the crotch, under the chin): the two move differently and pass through each other.
// The repair makes the change locally uniform in space there — each vertex near a crossing
// takes the mean change of every vertex within a radius of it on the input body, blended back
// to its own change over a second radius — so nearby surfaces move alike and keep the input's
// separation. The radius grows (5, 10, 20, 40, 80 mm) until no introduced crossing is left;
// when even the largest leaves some, the body takes the largest share of the repaired change
// (found to 1/64) that crosses nothing the input did not: a partial change, never a fold.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::adjust {

struct CrossingRepair {
  MatrixX3d V;            // the repaired body (V when nothing was introduced)
  double radius = 0;      // mm, the radius that removed them (0: none needed)
  int vertices_moved = 0; // vertices whose change the repair altered
  double share = 1;       // the share of the (repaired) change the body took
  int left = 0;           // introduced pairs left (0: the share makes sure of it)
};

// V0: the input body, V: the changed one (same topology F), input_pairs: V0's own crossings
// (self_intersections(V0, F)), introduced: the pairs V has and V0 has not (introduced_intersections;
// the caller has them from its own check). The floor stays where V's is.
CrossingRepair repair_introduced_crossings(const MatrixX3d& V0, const MatrixX3d& V, const MatrixX3i& F,
                                           const std::vector<std::pair<int32_t, int32_t>>& input_pairs,
                                           std::vector<std::pair<int32_t, int32_t>> introduced);

}  // namespace mnk::adjust
