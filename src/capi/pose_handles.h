// Handles of the posing C API (internal).
#pragma once

#include <memory>

#include "mesh/tri_mesh.h"
#include "pose/pose.h"

struct mnk_poser {
  std::shared_ptr<const mnk::pose::Poser> poser;
};

struct mnk_posed_body {
  mnk::TriMesh mesh;
  mnk::pose::PosedBody posed;
  std::shared_ptr<const mnk::pose::Poser> poser;  // its rig (names, skin weights) for reports and glTF
};
