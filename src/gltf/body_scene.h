// A body in template topology as a glTF scene: the rig's bones as joints (each at its head,
// oriented by its frame, in the pose the mesh is in), the rig's skin weights (each vertex's 4
// heaviest, renormalized), landmarks placed on the mesh. The mesh is bound in its own pose, so a
// host that moves the joints with glTF's linear skinning starts from exactly this body.
#pragma once

#include <vector>

#include "gltf/gltf_scene.h"
#include "measure/landmarks.h"
#include "pose/pose.h"

namespace mnk::gltf {

// The skeleton and skin of `posed` (made by `poser`; its mesh is scene.V) put into `scene`.
void add_skeleton(Scene& scene, const pose::Poser& poser, const pose::PosedBody& posed);

// Each landmark's position on scene.V. InvalidInputError when one refers to a vertex beyond it.
void add_landmarks(Scene& scene, const std::vector<measure::Landmark>& landmarks);

}  // namespace mnk::gltf
