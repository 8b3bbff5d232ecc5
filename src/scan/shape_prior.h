// The shape space prior of scan fitting: a linear model of bodies in template topology,
//   V(z) = mean + sum_j z_j * sd_j * basis_j,   z ~ N(0, I),
// the principal components of MakeHuman compositions (random_bodies.h) or of a population.
// Before any free-form deformation the fitter fits z and the rigid motion to the scan (a
// point-to-plane ICP in the space), so that holes, noise and a far start meet a whole body of
// the right size and build instead of a stretched template; the fine registration then
// deforms that body (fine_registration.h).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "makehuman/body_model.h"
#include "mesh/tri_mesh.h"
#include "scan/alignment.h"
#include "scan/scan_cloud.h"

namespace mnk::scan {

struct ShapeSpace {
  MatrixX3d mean;         // #V by 3, body frame (mm)
  Eigen::MatrixXd basis;  // 3 #V by k orthonormal columns, row 3 v + c
  Eigen::VectorXd sd;     // k standard deviations (mm)
  std::size_t size() const { return static_cast<std::size_t>(sd.size()); }
  MatrixX3d body(const Eigen::VectorXd& z) const;
};

// PCA of `samples` random compositions of `model` (seeded), keeping `components`; bodies in the
// body frame through to_body_frame (scale, y shift). InvalidInputError for components > samples - 1.
ShapeSpace makehuman_shape_space(const makehuman::BodyModel& model, double scale, double y_shift, int samples,
                                 int components, uint64_t seed);

// PCA of given bodies (each #V by 3, mm, body frame).
ShapeSpace shape_space_of(const std::vector<MatrixX3d>& bodies, int components);

struct PriorFitOptions {
  int iterations = 15;
  double prior_weight = 1.0;       // weight of |z|^2 against the data (per-vertex mm^2 units)
  double max_distance_mm = 200.0;  // first iteration's pair distance limit (thesis: 20 cm), shrinking to 20 mm
  double min_normal_cos = 0.5;     // normal compatibility (60 degrees)
  double landmark_weight = 10.0;   // per landmark, against one vertex pair
};

struct LandmarkPair {
  std::vector<std::pair<int32_t, double>> weights;  // template vertices and weights
  Eigen::Vector3d target;                            // on the scan: scan frame, mm
};

// Fits z, a scale about the mean body's floor centre and a rigid correction of `to_body` (scan
// -> body frame) to `cloud`, by point-to-plane pairs in both directions (body -> scan and
// scan -> body). Returns z; updates to_body; *scale holds the first iteration's sigma (the
// alignment's height ratio - 1) and gets the fitted one, the body being
// space.body(z) + sigma (mean - floor centre) (prior_body()). F: template faces (normals).
Eigen::VectorXd fit_shape_prior(const ShapeSpace& space, const MatrixX3i& F, const ScanCloud& cloud,
                                const std::vector<LandmarkPair>& landmarks, Rigid& to_body,
                                const PriorFitOptions& options = {}, double* scale = nullptr);

// The body of a prior fit: space.body(z) + sigma (mean - floor centre of the mean).
MatrixX3d prior_body(const ShapeSpace& space, const Eigen::VectorXd& z, double sigma);

}  // namespace mnk::scan
