// Meshes for the spectrum tests and benchmark: surfaces meshed in several ways, an isometrically
// bent tube, and MakeHuman bodies composed by adding morph targets to the base mesh.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"
#include "support/makehuman_bodies.h"

namespace mnk::test {

// A closed UV sphere: n_lat rings of latitude (poles excluded) by n_lon meridians, with a
// single vertex at each pole.
TriMesh uv_sphere(int n_lat, int n_lon, double radius = 1.0);

// An open tube (cylinder, n_around by n_along quads split into triangles) of the given radius
// and length. With bend != 0 the cross-section is bent from a circle into a flattened, kidney-
// like closed curve of the same length, vertices at equal arc length: an isometric deformation
// of the surface (edge lengths change only at second order in the mesh size).
TriMesh tube(int n_around, int n_along, double radius, double length, double bend = 0.0);

// The base body with weighted morph targets added (paths relative to the targets folder, e.g.
// "torso/torso-scale-horiz-incr.target"); the topology of makehuman_base_body()
// (support/makehuman_bodies.h).
TriMesh makehuman_body_with(const std::vector<std::pair<std::string, double>>& targets);

// `count` distinct adult bodies on the base topology, composed deterministically from three
// MakeHuman macro and torso targets with weights in [0, 1] (not statistically sampled).
std::vector<TriMesh> makehuman_sample_bodies(int count);

}  // namespace mnk::test
