// The step of a bound-constrained Gauss-Newton / Levenberg-Marquardt iteration: the
// minimiser of the quadratic model 0.5 dx' H dx + g' dx over lower <= x + dx <= upper, by a
// small active-set method (H is symmetric positive definite and small, n <= a few hundred).
#pragma once

#include <Eigen/Core>

namespace mnk::fit {

// H n by n SPD, g, x, lower, upper of length n with lower <= x <= upper. Returns dx.
// SolverError when H is not positive definite on the free variables.
Eigen::VectorXd bounded_quadratic_step(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                                       const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                                       const Eigen::VectorXd& upper);

}  // namespace mnk::fit
