// What the synthesizer's final refinement needs, precomputed per gender at build time: the
// Jacobian J of the tape's measured items with respect to the sample code (finite differences
// at the gender's mean body; the items are smooth and nearly linear in the code) and the
// covariance L of the gender's sample codes, folded into L J^T and J L J^T. A refinement step
// is then the conditional-Gaussian (minimum Mahalanobis) code change that moves the measured
// items onto their targets: delta = L J_A^T (J_A L J_A^T + D_A)^-1 r_A for any item subset A.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "measure/tape.h"
#include "model/sample_basis.h"

namespace mnk::model {

struct RefinementPrior {
  Eigen::MatrixXd LJt;   // r by q: L J^T (r = sample code rank, q = measured size items)
  Eigen::MatrixXd JLJt;  // q by q: J L J^T
};

// samples: indices into basis' samples of one gender; items: tape item indices, in size-item
// order. Measures the mean body and one step along every code direction (rank + 1 bodies) on
// `threads` threads. MeshError when the tape cannot measure the mean body or a step.
RefinementPrior compute_refinement_prior(const SampleBasis& basis, const std::vector<int32_t>& samples,
                                         const measure::Tape& tape, const std::vector<int>& items, int threads);

}  // namespace mnk::model
