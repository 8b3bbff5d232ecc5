// Fine registration (thesis 3.2.3), as a non-rigid ICP over per-vertex displacements d of the
// template body X (the shape prior's or the rough registration's result):
//
//   E(d) = sum_i c_i |P_i (x_i + d_i - p_i)|^2                       data, point to plane
//        + b sum_m |sum_v w_mv (x_v + d_v) - q_m|^2                  markers (landmarks)
//        + a sum_(i,j) in edges |d_i - d_j|^2                         smoothness of the field
//
// with P_i = n n^T + mu (I - n n^T) (n: the scan normal at the pair, mu = 0.1 a small
// point-to-point share that keeps vertices from sliding along the surface) and c_i in {0, 1}:
// a pair is rejected (outliers) when it is farther than the stage's distance limit, when the
// normals disagree by more than the angle limit, when the scan point lies on a hole's rim, or
// when it lies off to the side of the vertex by more than a few scan spacings (the nearest
// point of a vertex over a hole is on the rim, not below it). Rejected vertices follow their
// neighbours through the smoothness term: holes are left to the regularizer, and since d is
// a displacement from X, what fills a hole is the shape of X. The per-vertex affine maps of
// Eq. 3.14 are replaced by displacements with the membrane term, the translational part of
// Eq. 3.17; the stiffness a falls over the stages as in Algorithm 3.2.
#pragma once

#include <functional>
#include <vector>

#include "mesh/tri_mesh.h"
#include "scan/alignment.h"
#include "scan/scan_cloud.h"
#include "scan/shape_prior.h"

namespace mnk::scan {

struct FineStage {
  double stiffness;     // a
  double max_distance;  // mm
  int iterations;
};

struct FineOptions {
  std::vector<FineStage> stages = {{50.0, 40.0, 4}, {10.0, 20.0, 4}, {3.0, 10.0, 4}, {1.0, 8.0, 4}};
  double min_normal_cos = 0.5;   // 60 degrees
  double landmark_weight = 10.0; // b
  double tangent_share = 0.1;    // mu
  // A pair whose scan point lies more than max(side_spacings * scan spacing, min_side_mm) to
  // the side of the vertex is a rim pair (the vertex is over a hole) and rejected.
  double side_spacings = 4.0;
  double min_side_mm = 8.0;
};

struct FineResult {
  MatrixX3d V;                   // registered body, body frame
  std::vector<uint8_t> supported;  // #V: the vertex had an accepted pair in the last iteration
};

// `cancel` is polled once per iteration; returning true throws CancelledError.
FineResult fine_register(const MatrixX3d& X, const MatrixX3i& F, const ScanCloud& cloud, const Rigid& to_body,
                         const std::vector<LandmarkPair>& landmarks, const FineOptions& options,
                         const std::function<bool(int done, int total)>& cancel = {});

}  // namespace mnk::scan
