// How the tape gets a body into an item's posture. The tape itself knows no skeleton: it is
// given a MeshPoser (body/protocol_tape.cpp wraps pose::Poser), asks it once per measure()
// call for every posture the requested items need, and measures each item on its posture's
// mesh. The protocol table names its postures as ANSUR II does ("seated_elbow_flexed", ...);
// mesh_posture (protocol_items.cpp, the mapping's one home) names the mesh posture each is
// taken on.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "measure/gradient.h"
#include "mesh/tri_mesh.h"

namespace mnk::measure {

// The posing's derivative in the rest body (for the adjustment's Gauss-Newton): a gradient in
// the posed vertices becomes one in the rest vertices. A poser says what it holds fixed.
class PoseGradient {
 public:
  virtual ~PoseGradient() = default;
  // Replaces g (d value / d posed vertices) by d value / d rest vertices (uncompressed).
  virtual void pull_back(VertexGradient& g) const = 0;
};

struct PosedMesh {
  MatrixX3d V;  // the posed body, same topology and frame as the rest body
  // A seated posture's seat plane (the lowest point of the trunk and thighs); NaN otherwise.
  double seat_height = std::numeric_limits<double>::quiet_NaN();
  std::vector<int32_t> seat_vertices;  // the vertices at the seat plane (ties within 1e-6)
  // Set when pose() was asked for derivatives; valid while the poser lives.
  std::shared_ptr<const PoseGradient> gradient;
};

class MeshPoser {
 public:
  virtual ~MeshPoser() = default;
  // NotFoundError naming `posture` when the poser does not know it (checked when a tape is made).
  virtual void check_posture(const std::string& posture) const = 0;
  // The rest body V (template topology, the tape's frame) in each of `postures`, in order.
  // Throws an mnk::Error naming why when the body cannot be posed (e.g. a bone of zero length).
  // Must be safe to call from several threads at once.
  // With `derivatives`, each PosedMesh carries its PoseGradient (or none when the poser has no
  // derivative for that posture: its items then have none either).
  virtual std::vector<PosedMesh> pose(const MatrixX3d& V, const std::vector<std::string>& postures,
                                      bool derivatives) const = 0;
};

}  // namespace mnk::measure
