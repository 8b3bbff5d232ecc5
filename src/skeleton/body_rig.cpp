#include "skeleton/body_rig.h"

namespace mnk::skeleton {

BodyRig load_body_rig(const std::string& shared_dir) {
  BodyRig r;
  r.rig = read_rig(default_rig_path(shared_dir), kRigVertexLimit);
  r.weights = read_skin_weights(default_weights_path(shared_dir), r.rig, kRigBodyVertices, kRigVertexLimit);
  r.parts = body_parts(r.rig, r.weights);
  return r;
}

}  // namespace mnk::skeleton
