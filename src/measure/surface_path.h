// Lengths along the surface between two surface points, as a tape laid over the skin takes
// them. Between consecutive waypoints the path is the shortest plane section: among the planes
// that contain both points (a pencil around the chord), the one whose section arc joining
// them is shortest, found by a coarse scan and golden-section refinement of the plane's angle.
// On a sphere this is the great circle (exact); on a cylinder it is within 0.1% of the helix
// geodesic for arcs up to a quarter turn (0.7% at 160 degrees), which keeps measured paths'
// segments short (waypoints).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "measure/slice.h"
#include "mesh/topology.h"

namespace mnk::measure {

// A point on the surface and the faces it may lie in: its own face and the faces sharing a
// corner with it (so that a point on a vertex or an edge is found from any side).
struct SurfaceAnchor {
  Eigen::Vector3d p;
  std::vector<int32_t> faces;  // sorted
};

struct PathResult {
  double length = 0;
  bool ok = false;
  std::string why;  // when !ok: the walk hit the boundary, or no plane section joins the points
  // Only when asked for (record): the section plane and the edges (two vertices each) whose
  // crossings the path runs through from a, in order. The last one is the far end of the
  // path's last segment: the length ends at the point q of that segment nearest b, plus |b - q|
  // (zero when b lies on the segment). stationary: false when the shortest section's length
  // is not stationary in the plane's angle (shortest_plane_path only).
  Plane plane;
  std::vector<std::array<int32_t, 2>> crossings;
  bool stationary = true;
};

// Length of the arc of plane `plane` (which must contain a.p and b.p, up to rounding) from a to
// b, the shorter of the two walking directions; gives up on a direction longer than `cap`.
PathResult plane_arc_length(const MatrixX3d& V, const Topology& topo, const Plane& plane,
                            const SurfaceAnchor& a, const SurfaceAnchor& b, double cap, bool record = false);

// The shortest plane section joining a and b (see the header comment). normal: the surface
// normal near the points, which fixes the reference plane (the normal section) of the scan.
PathResult shortest_plane_path(const MatrixX3d& V, const Topology& topo, const SurfaceAnchor& a,
                               const SurfaceAnchor& b, const Eigen::Vector3d& normal, bool record = false);

// The faces that share a corner with face f (f included), sorted.
std::vector<int32_t> face_neighbourhood(const Topology& topo, int32_t f);

}  // namespace mnk::measure
