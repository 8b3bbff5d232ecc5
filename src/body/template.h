// The template body: MakeHuman hm08 base.obj, group `body`, in manikin's body frame, with its
// mirror map, joint centres and landmarks.
//
// Frame (every body manikin makes or measures): millimetres; Y up; the floor is y = 0 at the
// template's lowest body vertex; the body faces +Z; +X is the body's left. It is base.obj
// scaled by 100 (decimetres -> mm) and shifted in y only, so x = 0 is the mid-sagittal plane.
//
// Triangulation: base.obj's quads (a b c d) become triangles (a b c), (a c d), the fan from the
// first corner that mnk::io's OBJ reader applies to every polygon; the body's 13,378 quads give
// 26,756 triangles, in file order (quad q -> faces 2q, 2q + 1).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "measure/landmarks.h"
#include "mesh/tri_mesh.h"

namespace mnk::body {

struct JointCentre {
  std::string name;          // base.obj group name without "joint-", e.g. "l-elbow"
  Eigen::Vector3d position;  // mm, body frame: the mean of the group's cube vertices
};

struct Template {
  TriMesh mesh;                       // 13,380 vertices, 26,756 triangles, closed genus 0
  std::vector<int32_t> mirror;        // #V: mirror[v] is v's left/right counterpart (hm08.mirror)
  std::vector<JointCentre> joints;    // from base.obj's joint-* groups
  measure::LandmarkSet landmarks;     // surface landmarks (landmarks.csv) + joint points
  double scale = 100.0;               // body frame = scale * base.obj + (0, y_shift, 0)
  double y_shift = 0.0;
};

// Reads base.obj, hm08.mirror and the landmark table from `shared_dir` (the folder holding
// data/makehuman-hm08). Throws IoError/ParseError for missing or malformed files and MeshError
// when the body is not a closed, consistently oriented manifold.
Template load_template(const std::string& shared_dir);

// The same without the surface landmarks of landmarks.csv (joint points only): what the
// landmark placement rules (landmark_rules.h) start from.
Template load_template_geometry(const std::string& shared_dir);

// The same affine map applied to any positions in base.obj units (e.g. base + target offsets):
// V_dm #V by 3 decimetres, Y up -> body frame.
MatrixX3d to_body_frame(const MatrixX3d& V_dm, const Template& t);

enum class UpAxis { Y = 0, Z = 1 };
// Body frame -> export frame. Y: unchanged. Z: rotated +90 degrees about X, (x, y, z) ->
// (x, -z, y): Z up, the body faces -Y, +X still its left (right-handed, as Blender and most
// CAD tools expect for Z-up).
MatrixX3d to_up_axis(const MatrixX3d& V, UpAxis up);

// The hm08.mirror file: "v mirror side" rows. Throws ParseError, or InvalidInputError when it
// does not cover [0, n_vertices) or is not an involution.
std::vector<int32_t> read_mirror_map(const std::string& path, Eigen::Index n_vertices);

}  // namespace mnk::body
