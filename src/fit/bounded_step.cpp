#include "fit/bounded_step.h"

#include <Eigen/Cholesky>
#include <vector>

#include "core/error.h"

namespace mnk::fit {

Eigen::VectorXd bounded_quadratic_step(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                                       const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                                       const Eigen::VectorXd& upper) {
  const Eigen::Index n = g.size();
  if (H.rows() != n || H.cols() != n || x.size() != n || lower.size() != n || upper.size() != n)
    throw InvalidInputError("bounded_quadratic_step: sizes do not agree");
  // 0 free, -1 held at its lower bound, +1 held at its upper bound.
  std::vector<int> state(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(n);
  for (Eigen::Index round = 0; round <= 2 * n + 1; ++round) {
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int s = state[static_cast<std::size_t>(i)];
      if (s == 0) free.push_back(i);
      else dx[i] = (s < 0 ? lower[i] : upper[i]) - x[i];
    }
    if (!free.empty()) {
      const auto nf = static_cast<Eigen::Index>(free.size());
      Eigen::MatrixXd Hf(nf, nf);
      Eigen::VectorXd rhs(nf);
      for (Eigen::Index a = 0; a < nf; ++a) {
        rhs[a] = -g[free[a]];
        for (Eigen::Index i = 0; i < n; ++i)
          if (state[static_cast<std::size_t>(i)] != 0) rhs[a] -= H(free[a], i) * dx[i];
        for (Eigen::Index b = 0; b < nf; ++b) Hf(a, b) = H(free[a], free[b]);
      }
      const Eigen::LLT<Eigen::MatrixXd> llt(Hf);
      if (llt.info() != Eigen::Success) throw SolverError("bounded_quadratic_step: the model Hessian is not positive definite");
      const Eigen::VectorXd df = llt.solve(rhs);
      for (Eigen::Index a = 0; a < nf; ++a) dx[free[a]] = df[a];
    }
    bool changed = false;
    // Free variables that left their box are held at the bound they crossed.
    for (Eigen::Index i : free) {
      if (x[i] + dx[i] < lower[i]) state[static_cast<std::size_t>(i)] = -1, changed = true;
      else if (x[i] + dx[i] > upper[i]) state[static_cast<std::size_t>(i)] = +1, changed = true;
    }
    if (changed) continue;
    // Held variables whose gradient points into the box are released (one at a time).
    const Eigen::VectorXd grad = H * dx + g;
    for (Eigen::Index i = 0; i < n && !changed; ++i) {
      const int s = state[static_cast<std::size_t>(i)];
      if ((s < 0 && grad[i] < 0) || (s > 0 && grad[i] > 0)) state[static_cast<std::size_t>(i)] = 0, changed = true;
    }
    if (!changed) break;
  }
  return (x + dx).cwiseMax(lower).cwiseMin(upper) - x;
}

}  // namespace mnk::fit
