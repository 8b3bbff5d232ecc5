// The manifold's local weights are an affine combination that extrapolates when the shape
// parameter lies outside its local space (large negative weights give blended edge lengths
// <= 0). The synthesis keeps the blend an interpolation by projecting them onto the simplex.
#pragma once

#include <Eigen/Core>

namespace mnk::synth {

// The Euclidean projection of w onto {x : x >= 0, sum x = 1} (sort-based, exact).
// InvalidInputError for an empty or non-finite w.
Eigen::VectorXd project_to_simplex(const Eigen::VectorXd& w);

}  // namespace mnk::synth
