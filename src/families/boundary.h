// Percentile and boundary manikins (multivariate accommodation): for k key items and an
// accommodation level a, the population's ellipsoid (x - mu)^T S^{-1} (x - mu) <= c^2; its 2k
// axis points (along the principal axes) and optionally its 2^k diagonal points (the corners of
// the principal box, scaled onto the ellipsoid) are the boundary manikins.
//
// The radius c comes in two kinds. For a Gaussian population c^2 is the chi-square quantile of
// a for k degrees of freedom. For real people it is calibrated on the people the ellipsoid is
// fitted to: body sizes are not Gaussian (weight and girths are skewed, their Mahalanobis
// distances have a heavier tail than chi-square: for the default model's men the calibrated 99%
// c^2 in stature and weight is 11.25 where chi-square says 9.21), so the chi-square ellipsoid
// holds fewer people than asked at 95% and 99% (docs/families.md).
#pragma once

#include <string>
#include <vector>

#include "families/size_gaussian.h"

namespace mnk::families {

// The p-th percentile (0 < percent < 100) of a normal item: mean + Phi^{-1}(percent/100) sd.
double percentile_value(double mean, double sd, double percent);

struct BoundaryPoint {
  std::string name;        // "axis1+", "axis1-", ..., "diag+-+"
  Eigen::VectorXd values;  // k key item values
};

struct BoundaryFamily {
  double radius = 0;      // c: the ellipsoid's Mahalanobis radius
  Gaussian key;           // the key items' marginal Gaussian
  std::vector<BoundaryPoint> points;
};

// The family of a Gaussian population, radius from the chi-square law. Key items: indices into
// g (1 <= k <= 8 with diagonals, any k without); accommodation in (0, 1). The principal axes are
// ordered by decreasing variance; each axis's sign is chosen so that its largest component is
// positive (a reproducible orientation).
BoundaryFamily boundary_family(const Gaussian& g, const std::vector<int>& key_items, double accommodation,
                               bool diagonals);

// The family of a set of people (rows; columns the items key_items index): centre and
// covariance are their sample mean and covariance (divisor n - 1) in the key items, and the
// radius is calibrated on them, calibrated_radius below. InvalidInputError for non-finite values
// and for too few people to calibrate the level.
BoundaryFamily boundary_family_of_people(const Eigen::MatrixXd& people, const std::vector<int>& key_items,
                                         double accommodation, bool diagonals);

// The radius whose ellipsoid about the people's own mean and covariance holds the share
// `accommodation` of new people from their population: the ceil(a (n + 1))-th smallest of the
// n people's leave-one-out Mahalanobis distances (each person against the mean and covariance of
// the other n - 1, so that every distance is that of a person the fit has not seen). It is the
// rank rule of conformal prediction in its jackknife form: no distribution is assumed, and new
// people from the same population fall inside with probability close to a (the tests check it on
// a heavy-tailed population). X: n people by k items. InvalidInputError when n <= k + 2, or when ceil(a (n + 1)) > n (too few people for
// the level: at most n / (n + 1) can be calibrated).
double calibrated_radius(const Eigen::MatrixXd& X, double accommodation);

// The share of rows of X (people by the key items) inside the family's ellipsoid.
double coverage(const BoundaryFamily& family, const Eigen::MatrixXd& X);

}  // namespace mnk::families
