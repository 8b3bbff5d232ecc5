// Definitions of the opaque C handles (internal).
#pragma once

#include "mesh/tri_mesh.h"

struct mnk_mesh {
  mnk::TriMesh mesh;
};
