// Completion of missing body sizes by the conditional mean of a multivariate Gaussian fitted to
// a training population: u_m = mu_m + S_mg S_gg^{-1} (u_g - mu_g). With the sample covariance
// this equals ordinary least squares from the given items to each missing one, fitted jointly.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/retryable_once.h"
#include "core/shared_matrix.h"

namespace mnk::synth {

// The mean and covariance are computed at the first use, not by the constructor: a loaded
// model holds one completion per gender, and their N x p temporaries cost 4-5 ms of first page
// touches each when a model is opened (issue 20), although a body needs one gender's.
// Thread-safe: the first use computes while other threads wait, later ones read.
class GaussianCompletion {
 public:
  using Values = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // U: N by p population values (one row per person, one column per item), finite, N > p,
  // no item constant; InvalidInputError otherwise. Shared, not copied (a loaded model's are in
  // place in its file). ridge: added to the covariance diagonal in units of each item's
  // variance (keeps S_gg invertible when given items are nearly collinear); 0 gives plain OLS.
  explicit GaussianCompletion(SharedMatrix<Values> U,
                              double ridge = 1e-9);

  Eigen::Index item_count() const { return U_.cols(); }
  const Eigen::VectorXd& mean() const { return moments().mean; }
  const Eigen::MatrixXd& covariance() const { return moments().cov; }

  // All p values: the given ones unchanged, the others their conditional mean.
  // given: distinct item indices; values: their values. InvalidInputError on bad indices,
  // duplicates, or non-finite values.
  Eigen::VectorXd complete(const std::vector<int>& given, const Eigen::VectorXd& values) const;

  // Conditional standard deviation of every item given `given` (0 for given items).
  Eigen::VectorXd conditional_sd(const std::vector<int>& given) const;

 private:
  struct Moments {
    Eigen::VectorXd mean;
    Eigen::MatrixXd cov;
  };
  // Computed by the first call (a failure leaves the next call to try again).
  const Moments& moments() const;

  SharedMatrix<Values> U_;
  double ridge_;
  RetryableOnce<Moments> moments_;
};

}  // namespace mnk::synth
