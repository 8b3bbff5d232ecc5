// An estimate of the manifold's dimension m from local explained variance: in each
// neighbourhood, the smallest d whose top-d Gram eigenvalues explain `threshold` of the local
// variance; the estimate is the median over neighbourhoods.
#pragma once

#include <vector>

#include "manifold/local_space.h"

namespace mnk::manifold {

struct DimensionEstimate {
  int estimate = 0;                // median of the local dimensions
  double threshold = 0.0;          // fraction of local variance the local dimension explains
  std::vector<int> histogram;      // histogram[d - 1] = neighbourhoods of local dimension d
  Eigen::VectorXd mean_explained;  // mean_explained[d - 1] = mean fraction explained by d axes
};

// eigs  local Gram eigenpairs of every neighbourhood (all with the same k); 0 < threshold < 1.
DimensionEstimate estimate_dimension(const std::vector<LocalEigen>& eigs, double threshold);

}  // namespace mnk::manifold
