// Completion of missing body sizes by the conditional mean of a multivariate Gaussian fitted to
// a training population: u_m = mu_m + S_mg S_gg^{-1} (u_g - mu_g). With the sample covariance
// this equals ordinary least squares from the given items to each missing one, fitted jointly.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mnk::synth {

class GaussianCompletion {
 public:
  // U: N by p population values (one row per person, one column per item), finite, N > p.
  // ridge: added to the covariance diagonal in units of each item's variance (keeps S_gg
  // invertible when given items are nearly collinear); 0 gives plain OLS.
  explicit GaussianCompletion(const Eigen::MatrixXd& U, double ridge = 1e-9);

  Eigen::Index item_count() const { return mean_.size(); }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& covariance() const { return cov_; }

  // All p values: the given ones unchanged, the others their conditional mean.
  // given: distinct item indices; values: their values. InvalidInputError on bad indices,
  // duplicates, or non-finite values.
  Eigen::VectorXd complete(const std::vector<int>& given, const Eigen::VectorXd& values) const;

  // Conditional standard deviation of every item given `given` (0 for given items).
  Eigen::VectorXd conditional_sd(const std::vector<int>& given) const;

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd cov_;
};

}  // namespace mnk::synth
