// Derivatives of tape items with respect to the body's vertex positions, as the adjustment's
// Gauss-Newton needs them (docs/adjustment.md, "Analytic gradients"). A gradient is sparse:
// a girth or a surface path depends on the few hundred vertices of the edges it crosses and of
// its landmarks' faces, a height on two vertices. Only weight and volume are dense.
//
// Pieces shared by the item kinds (tape_gradient.cpp chains them):
//  - a point that is a fixed combination of vertices (a landmark, a joint centre);
//  - a plane crossing of edge (a, b), x = x_a + t (x_b - x_a) with t = d_a / (d_a - d_b),
//    d = n . x - c, differentiated exactly in the vertices and in the plane (n, c);
//  - the perimeter of a convex hull, whose derivative in each hull point is the sum of the unit
//    vectors of its two hull edges (points inside the hull do not count).
// A tape that measures a posed body maps the posed gradient back to the rest vertices through
// the per-vertex skinning matrices: posing is linear in the rest vertices for fixed joint
// transforms (pull_back below).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::measure {

class VertexGradient {
 public:
  // Adds g to d(value)/d(V row v).
  void add(int32_t v, const Eigen::Vector3d& g) {
    vertex_.push_back(v);
    d_.push_back(g);
  }
  void add_axis(int32_t v, int axis, double g) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[axis] = g;
    add(v, e);
  }
  // Room for n terms in all (a caller that knows how many it adds).
  void reserve(std::size_t n) {
    vertex_.reserve(n);
    d_.reserve(n);
  }
  void scale(double s);
  void append(const VertexGradient& other, double s = 1.0);
  // Sums repeated vertices and sorts by vertex (call before reading terms()).
  void compress();
  const std::vector<int32_t>& vertices() const { return vertex_; }
  const std::vector<Eigen::Vector3d>& derivatives() const { return d_; }
  std::size_t size() const { return vertex_.size(); }
  // #V by 3 dense form.
  MatrixX3d dense(Eigen::Index n_vertices) const;
  // A posed tape's gradient on the rest vertices: g_rest(v) = A_v^T g_posed(v), where posed_v =
  // M_v [rest_v; 1] and A_v is the left 3x3 block of M_v (pose/skinning.h blend_transforms).
  void pull_back(const std::vector<Eigen::Matrix<double, 3, 4>>& M);

 private:
  std::vector<int32_t> vertex_;
  std::vector<Eigen::Vector3d> d_;
};

// The derivative of a plane's crossing of edge (a, b) (the point edge_crossing gives) carried
// to the edge's vertices and to the plane: g is d(value)/dx of the crossing point x.
// Adds to `out` for the vertices; to gn (d/dn, n the plane's unit normal) and gc (d/dc).
void crossing_gradient(const MatrixX3d& V, const Eigen::Vector3d& n, double c, int32_t a, int32_t b,
                       const Eigen::Vector3d& g, VertexGradient& out, Eigen::Vector3d& gn, double& gc);

// The convex hull of planar points, as indices into `points` in counter-clockwise order (the
// first not repeated); equal points count once. Fewer than 2 distinct points give one or none.
std::vector<int> convex_hull_indices(const std::vector<Eigen::Vector2d>& points);

// d(perimeter)/d(point) of the convex hull of `points` (convex_hull_perimeter's value): one 2-D
// vector per input point, zero for points not on the hull.
std::vector<Eigen::Vector2d> hull_perimeter_gradient(const std::vector<Eigen::Vector2d>& points);

}  // namespace mnk::measure
