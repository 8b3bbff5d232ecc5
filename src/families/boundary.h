// Percentile and boundary manikins (multivariate accommodation): for k key items and an
// accommodation level a, the population's ellipsoid (x - mu)^T S^{-1} (x - mu) <= c^2 with
// c^2 the chi-square quantile of a for k degrees of freedom holds the share a of a Gaussian
// population; its 2k axis points (along the principal axes) and optionally its 2^k diagonal
// points (the corners of the principal box, scaled onto the ellipsoid) are the boundary
// manikins.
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

// Key items: indices into g (1 <= k <= 8 with diagonals, any k without); accommodation in
// (0, 1). The principal axes are ordered by decreasing variance; each axis's sign is chosen so
// that its largest component is positive (a reproducible orientation).
BoundaryFamily boundary_family(const Gaussian& g, const std::vector<int>& key_items, double accommodation,
                               bool diagonals);

// The share of rows of X (people by the key items) inside the family's ellipsoid.
double coverage(const BoundaryFamily& family, const Eigen::MatrixXd& X);

}  // namespace mnk::families
