// The rig every body in template topology shares: the MakeHuman skeleton, its skin weights on
// the 13,380 body vertices and the body part of each vertex. Read once from the shared data;
// immutable afterwards, so one instance can serve any number of threads.
#pragma once

#include <string>

#include "skeleton/body_parts.h"
#include "skeleton/rig.h"
#include "skeleton/skin_weights.h"

namespace mnk::skeleton {

inline constexpr int64_t kRigVertexLimit = 19158;   // base.obj, which the rig files index
inline constexpr int64_t kRigBodyVertices = 13380;  // the body group: vertices 0..13379

struct BodyRig {
  Rig rig;
  SkinWeights weights;  // #13,380 body vertices
  BodyPartMap parts;
};

// Reads default.mhskel and default_weights.mhw from shared_dir/data/makehuman-rig (errors as
// read_rig / read_skin_weights).
BodyRig load_body_rig(const std::string& shared_dir);

}  // namespace mnk::skeleton
