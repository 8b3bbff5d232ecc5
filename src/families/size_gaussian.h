// The population's body sizes as a multivariate Gaussian (the one the synthesizer's completion
// uses: mean and covariance of a gender's sample sizes), and what the CAD workflows do with it:
// condition on given items, move some items' marginals onto targets, draw people.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace mnk::families {

struct Gaussian {
  Eigen::VectorXd mean;  // p
  Eigen::MatrixXd cov;   // p by p, symmetric positive semi-definite
};

// InvalidInputError when sizes disagree or a value is not finite.
void check_gaussian(const Gaussian& g);

// The distribution given items[k] = values[k]: the conditional mean and covariance over all p
// items (the given items fixed: zero variance). InvalidInputError for bad or repeated indices.
Gaussian condition(const Gaussian& g, const std::vector<int>& items, const Eigen::VectorXd& values);

struct MarginalTarget {
  int item = -1;      // index into the Gaussian
  double mean = 0;
  double sd = 0;      // > 0
};

// Reweights the population to other marginals (e.g. a civilian survey's means and standard
// deviations): the target items get the target means and standard deviations and keep their
// correlations with each other; every other item follows through its regression on them
// (its conditional distribution given the target items is unchanged). Exact for Gaussians.
Gaussian with_marginals(const Gaussian& g, const std::vector<MarginalTarget>& targets);

// n people drawn from g (n by p), reproducibly from `seed` on every platform (SplitMix64 and
// Box-Muller, a symmetric square root of the covariance). When lo / hi are given (p each),
// draws with any item outside [lo, hi] are redrawn; *rejected counts them. RangeError when
// fewer than 1 in 1000 draws fall inside.
Eigen::MatrixXd draw(const Gaussian& g, std::size_t n, uint64_t seed, const Eigen::VectorXd* lo = nullptr,
                     const Eigen::VectorXd* hi = nullptr, std::size_t* rejected = nullptr);

// (x - mean)^T cov^{-1} (x - mean) over the items `items` (a sub-Gaussian).
double mahalanobis_squared(const Gaussian& g, const Eigen::VectorXd& x);

// The marginal Gaussian of some items.
Gaussian marginal(const Gaussian& g, const std::vector<int>& items);

}  // namespace mnk::families
