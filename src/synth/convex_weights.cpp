#include "synth/convex_weights.h"

#include <algorithm>
#include <functional>
#include <vector>

#include "core/error.h"

namespace mnk::synth {

Eigen::VectorXd project_to_simplex(const Eigen::VectorXd& w) {
  if (w.size() == 0) throw InvalidInputError("cannot project an empty weight vector onto the simplex");
  if (!w.allFinite()) throw InvalidInputError("weights to project onto the simplex are not finite");
  // x = max(w - tau, 0) with tau chosen so that the kept entries sum to 1.
  std::vector<double> u(w.data(), w.data() + w.size());
  std::sort(u.begin(), u.end(), std::greater<double>());
  double sum = 0, tau = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    sum += u[k];
    const double t = (sum - 1.0) / static_cast<double>(k + 1);
    if (u[k] - t > 0) tau = t;
  }
  Eigen::VectorXd x = (w.array() - tau).max(0.0).matrix();
  return x / x.sum();  // exact sum 1 despite rounding
}

}  // namespace mnk::synth
