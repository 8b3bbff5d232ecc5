// Definitions of the opaque C handles (internal).
#pragma once

#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

struct mnk_mesh {
  mnk::TriMesh mesh;
  std::vector<std::string> warnings;  // what the file reader accepted with a warning
};
