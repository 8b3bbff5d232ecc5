// A scan as registration sees it: points in millimetres with unit normals, whatever the file
// held (a triangle mesh of any topology, or points only), and the units it was found in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::scan {

enum class Units { Millimetres = 0, Metres = 1 };
const char* units_name(Units u);

// Units of a standing human scan from its extent along its principal axis (its height):
// 0.3 to 3 file units is metres, 300 to 3000 millimetres. Anything else (centimetres, inches,
// a scan of something else) is RangeError naming the extent, never a guess.
Units detect_units(const MatrixX3d& P);

struct ScanCloud {
  MatrixX3d P;                    // #P by 3, mm, the scan's own frame (axes as in the file)
  MatrixX3d N;                    // #P by 3 unit normals; their sign is made outward by
                                  // orient_normals once a template is near
  std::vector<uint8_t> boundary;  // #P: 1 for a point on a boundary edge of the scan mesh
                                  // (the rim of a hole); always 0 for a points-only scan
  Units units = Units::Millimetres;
  bool had_faces = false;         // the file held triangles (normals from them)
  double spacing = 0;             // median distance of a point to its nearest other point, mm
};

// The scan cloud of a mesh read from a file: units detected (or forced with `units`), points
// scaled to mm, normals from the faces (area-weighted) or, for points only, from the 12 nearest
// neighbours (local principal axes). Points used by no face of a mesh that has faces are kept
// and get neighbour normals too. InvalidInputError for fewer than 100 points or non-finite
// coordinates; RangeError from detect_units.
ScanCloud make_scan_cloud(const TriMesh& scan, const Units* units = nullptr);

// Flips each scan normal to agree with the normal of the nearest vertex of a body lying close
// to the scan (V, VN: its vertices and unit vertex normals), so that normal compatibility can
// tell the front of a thigh from the back of the other.
void orient_normals(ScanCloud& cloud, const MatrixX3d& V, const MatrixX3d& VN);

// Area-weighted unit vertex normals of a triangle mesh (zero rows for unused vertices).
MatrixX3d vertex_normals(const MatrixX3d& V, const MatrixX3i& F);

}  // namespace mnk::scan
