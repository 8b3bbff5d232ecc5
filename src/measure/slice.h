// Plane sections of a triangle mesh: the loops a plane cuts out of the surface, found by
// walking from face to face across the edges whose endpoints lie on opposite sides.
// A vertex exactly on the plane counts as being on its positive side (a symbolic
// perturbation), so every face is crossed by 0 or 2 of its edges and loops never branch.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "mesh/topology.h"
#include "mesh/tri_mesh.h"

namespace mnk::measure {

struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitY();  // unit normal
  double c = 0;                                  // points x with n . x = c
  double distance(const Eigen::Vector3d& x) const { return n.dot(x) - c; }
  Eigen::Vector3d u() const;  // an in-plane unit vector, fixed by n (deterministic)
  Eigen::Vector3d w() const;  // n x u
  Eigen::Vector2d to_2d(const Eigen::Vector3d& x) const { return {u().dot(x), w().dot(x)}; }
};

struct SliceLoop {
  std::vector<Eigen::Vector3d> points;  // one per crossed edge, in walking order
  std::vector<std::array<int32_t, 2>> edges;  // the crossed edge (its two vertices) of each point
  bool closed = true;                   // false when the walk ran into the mesh boundary
};

// Reusable per-call scratch (a face stamp per face), so slicing allocates nothing per plane.
struct SliceScratch {
  std::vector<uint32_t> stamp;
  uint32_t current = 0;
  void begin(std::size_t n_faces);
};

// Sign of a vertex against the plane, with the perturbation described above.
inline bool positive_side(const Plane& p, const Eigen::Vector3d& x) { return p.distance(x) >= 0.0; }

// The point where the plane crosses edge (a, b) of V; the endpoints must be on opposite sides.
Eigen::Vector3d edge_crossing(const MatrixX3d& V, const Plane& p, int32_t a, int32_t b);

// The corner pair (k, k + 1) of face f whose edges the plane crosses; returns the number of
// crossed edges (0 or 2) and writes their local edge numbers (0..2) to k_out.
int crossed_edges(const MatrixX3d& V, const MatrixX3i& F, const Plane& p, Eigen::Index f, int k_out[2]);

// All loops of the plane through the faces listed in `candidates` (every face when empty).
// Loops that leave the candidate set are followed anyway (adjacency is global).
std::vector<SliceLoop> slice_loops(const MatrixX3d& V, const Topology& topo, const Plane& p,
                                   const std::vector<int32_t>& candidates, SliceScratch& scratch);

// Distance in the plane between the projection of q and the polygon of `loop`: 0 when it lies
// inside, else the distance to the nearest segment.
double planar_distance(const SliceLoop& loop, const Plane& p, const Eigen::Vector3d& q);

// Perimeter of the convex hull of the loop's points, measured in the plane. side = +1 or -1
// first clips the (closed) loop to the half-space side * x >= 0, adding the points where it
// crosses x = 0; side = 0 uses the whole loop.
double hull_perimeter(const SliceLoop& loop, const Plane& p, int side = 0);

// d(hull_perimeter)/d(loop point): one 3-D vector per point of `loop` (zero off the hull),
// the points where a clipped loop crosses x = 0 carried to the two points they interpolate.
// The plane's own motion is not in it (the points are taken as lying in the plane, where a
// tilt of the plane changes the projected lengths only to second order).
std::vector<Eigen::Vector3d> hull_perimeter_gradient(const SliceLoop& loop, const Plane& p, int side = 0);

}  // namespace mnk::measure
