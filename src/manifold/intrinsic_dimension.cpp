#include "manifold/intrinsic_dimension.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace mnk::manifold {

DimensionEstimate estimate_dimension(const std::vector<LocalEigen>& eigs, double threshold) {
  if (!(threshold > 0.0 && threshold < 1.0))
    throw InvalidInputError("explained-variance threshold " + std::to_string(threshold) + " must lie in (0, 1)");
  if (eigs.empty()) throw InvalidInputError("no neighbourhoods to estimate a dimension from");
  const Eigen::Index k = eigs.front().values.size();
  DimensionEstimate out;
  out.threshold = threshold;
  out.histogram.assign(static_cast<std::size_t>(k), 0);
  out.mean_explained = Eigen::VectorXd::Zero(k);
  std::vector<int> local(eigs.size());
  for (std::size_t i = 0; i < eigs.size(); ++i) {
    const Eigen::VectorXd& lam = eigs[i].values;
    const double total = lam.sum();
    double cum = 0.0;
    int d = static_cast<int>(k);
    for (Eigen::Index j = 0; j < k; ++j) {
      cum += lam[j];
      const double frac = total > 0.0 ? cum / total : 1.0;
      out.mean_explained[j] += frac;
      if (frac >= threshold && d == static_cast<int>(k)) d = static_cast<int>(j) + 1;
    }
    local[i] = d;
    ++out.histogram[static_cast<std::size_t>(d - 1)];
  }
  out.mean_explained /= static_cast<double>(eigs.size());
  auto mid = local.begin() + static_cast<std::ptrdiff_t>((local.size() - 1) / 2);
  std::nth_element(local.begin(), mid, local.end());
  out.estimate = *mid;
  return out;
}

}  // namespace mnk::manifold
