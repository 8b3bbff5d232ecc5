// Locating ../shared and making small test meshes.
#pragma once

#include <cstdlib>
#include <string>

#include "mesh/tri_mesh.h"

namespace mnk::test {

// The shared data folder: $MANIKIN_SHARED_DIR, else the path CMake was configured with.
inline std::string shared_dir() {
  if (const char* env = std::getenv("MANIKIN_SHARED_DIR"); env && *env) return env;
  return MANIKIN_DEFAULT_SHARED_DIR;
}

inline std::string makehuman_base_obj() { return shared_dir() + "/data/makehuman-hm08/base.obj"; }

// A closed icosphere of `subdivisions` 4:1 refinements, radius r, outward counter-clockwise.
TriMesh icosphere(int subdivisions, double radius = 1.0);

// A closed torus with major radius R, minor r, n_major x n_minor quads split into triangles.
// `staggered`: each ring is rotated by half a step from the one before and the quads are split
// along alternating diagonals, a second meshing of the same surface (n_major must be even so
// that the stagger closes up).
TriMesh torus(int n_major, int n_minor, double R, double r, bool staggered = false);

// An open square grid (n x n quads) in the z = 0 plane, side length 1: one boundary loop.
TriMesh grid(int n);

}  // namespace mnk::test
