// How the tape gets a body into an item's posture. The tape itself knows no skeleton: it is
// given a MeshPoser (body/protocol_tape.cpp wraps pose::Poser), asks it once per measure()
// call for every posture the requested items need, and measures each item on its posture's
// mesh. The protocol table names its postures as ANSUR II does ("seated_elbow_flexed", ...);
// mesh_posture (protocol_items.cpp, the mapping's one home) names the mesh posture each is
// taken on.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::measure {

struct PosedMesh {
  MatrixX3d V;  // the posed body, same topology and frame as the rest body
  // A seated posture's seat plane (the lowest point of the trunk and thighs); NaN otherwise.
  double seat_height = std::numeric_limits<double>::quiet_NaN();
};

class MeshPoser {
 public:
  virtual ~MeshPoser() = default;
  // NotFoundError naming `posture` when the poser does not know it (checked when a tape is made).
  virtual void check_posture(const std::string& posture) const = 0;
  // The rest body V (template topology, the tape's frame) in each of `postures`, in order.
  // Throws an mnk::Error naming why when the body cannot be posed (e.g. a bone of zero length).
  // Must be safe to call from several threads at once.
  virtual std::vector<PosedMesh> pose(const MatrixX3d& V, const std::vector<std::string>& postures) const = 0;
};

}  // namespace mnk::measure
