// Volume meshes from closed surfaces by TetGen. TetGen is AGPL: manikin never links it; it runs
// Debian's `tetgen` program as a separate process on a .smesh in a private temporary directory
// and reads its .node/.ele/.face back. Boundary Steiner points lie on the input facets, so the
// tet volume equals the surface's enclosed volume (up to rounding).
#pragma once

#include <string>

#include "mesh/tri_mesh.h"
#include "tetra/tet_mesh.h"

namespace mnk::tetra {

// Bounds of the options (the one home of these numbers; the C API and CLI refer to them).
constexpr double kMinQuality = 1.0;      // TetGen may not terminate for radius-edge bounds below ~1
constexpr double kDefaultQuality = 2.0;  // TetGen's own default bound for -q
constexpr double kDefaultTimeoutSeconds = 600;

struct TetgenOptions {
  double quality = kDefaultQuality;  // max radius-edge ratio (-q); 0 = no quality refinement,
                                     // else >= kMinQuality
  double max_volume = 0;             // max tet volume (-a), surface units cubed; 0 = unbounded
  bool keep_surface = false;         // -Y: no Steiner points on the surface (its triangles stay
                                     // the boundary faces exactly)
  double timeout_seconds = kDefaultTimeoutSeconds;
  std::string program = "tetgen";    // name on PATH or a path
};

// InvalidInputError for an option out of its range.
void check_options(const TetgenOptions& options);

// The command-line switches for TetGen (e.g. "-pzq2a100"), from checked options.
std::string tetgen_switches(const TetgenOptions& options);

// The volume mesh of a closed surface. Errors: MeshError when the surface is not watertight
// (before running anything) or when TetGen rejects it (self-intersections, ...; its message is
// quoted); NotFoundError when the program is not found ("apt-get install tetgen"); Error with
// MNK_ERROR when it times out; ParseError when its output cannot be read.
TetMesh tetrahedralize(const TriMesh& surface, const TetgenOptions& options = {});

}  // namespace mnk::tetra
