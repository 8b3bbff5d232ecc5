// Non-negative least squares in Gram form: minimise 0.5 w'Gw - c'w over w >= 0 (G symmetric
// positive definite), by the active-set method of Lawson and Hanson (1974, ch. 23) as
// Bro and De Jong (1997) write it for G = A'A, c = A'b. Exact up to the stopping tolerance
// and finite: every outer step adds one variable, every inner step removes at least one.
#pragma once

#include <Eigen/Core>

namespace mnk::skeleton {

// SolverError when G is not positive definite on a passive set or the method does not settle
// in 3n outer steps.
Eigen::VectorXd nnls_gram(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double tolerance = 1e-12);

}  // namespace mnk::skeleton
