// Initial alignment of a scan to the template (thesis 3.2.1): a rigid motion that takes the
// scan into the body frame (mm, Y up, facing +Z), from landmark pairs when they are given,
// otherwise found automatically.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::scan {

struct Rigid {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return R * x + t; }
  MatrixX3d apply(const MatrixX3d& X) const;
  Rigid inverse() const;
  Rigid then(const Rigid& next) const;  // next after this
};

// The rotation, translation and (with_scale) scale s minimising sum |s R a_i + t - b_i|^2
// (thesis Eqs. 3.1 to 3.6, in the closed form of Umeyama's SVD, which also rules out
// reflections). A and B: n >= 3 rows. InvalidInputError when the points are collinear.
Rigid fit_rigid(const MatrixX3d& A, const MatrixX3d& B, double* scale = nullptr);

// The automatic alignment of a standing human: the scan's principal axis is taken as vertical
// (either sign), then 12 headings about it (every 30 degrees) are each refined by a short
// trimmed ICP against the template scaled to the scan's height, and the candidate with the
// smallest symmetric residual is refined further with tilt allowed. template_V: the template
// (body frame). Returns the motion scan -> body frame; *template_scale the height ratio.
Rigid auto_align(const MatrixX3d& scan_points, const MatrixX3d& template_V, double* template_scale);

// The body V scaled by s about its floor centre (x, z of its centroid, y of its lowest vertex):
// the template at a scan's height.
MatrixX3d scaled_about_floor(const MatrixX3d& V, double s);

// Trimmed point-to-point ICP of `points` (moved by `start`) onto the fixed `target`,
// `iterations` steps keeping the `keep` share of closest pairs. Returns the refined motion and
// writes the trimmed mean distance.
Rigid icp_rigid(const MatrixX3d& points, const MatrixX3d& target, const Rigid& start, int iterations, double keep,
                double* mean_distance);

}  // namespace mnk::scan
