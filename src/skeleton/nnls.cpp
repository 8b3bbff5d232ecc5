#include "skeleton/nnls.h"

#include <Eigen/Cholesky>
#include <vector>

#include "core/error.h"

namespace mnk::skeleton {
namespace {

// The unconstrained minimiser over the passive set P (zero elsewhere).
Eigen::VectorXd solve_passive(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, const std::vector<char>& passive) {
  std::vector<Eigen::Index> p;
  for (Eigen::Index i = 0; i < c.size(); ++i)
    if (passive[static_cast<std::size_t>(i)]) p.push_back(i);
  const auto m = static_cast<Eigen::Index>(p.size());
  Eigen::MatrixXd Gp(m, m);
  Eigen::VectorXd cp(m);
  for (Eigen::Index a = 0; a < m; ++a) {
    cp[a] = c[p[a]];
    for (Eigen::Index b = 0; b < m; ++b) Gp(a, b) = G(p[a], p[b]);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(Gp);
  if (llt.info() != Eigen::Success) throw SolverError("nnls: the Gram matrix is not positive definite");
  const Eigen::VectorXd sp = llt.solve(cp);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(c.size());
  for (Eigen::Index a = 0; a < m; ++a) s[p[a]] = sp[a];
  return s;
}

}  // namespace

Eigen::VectorXd nnls_gram(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double tolerance) {
  const Eigen::Index n = c.size();
  if (G.rows() != n || G.cols() != n) throw InvalidInputError("nnls: G and c sizes differ");
  std::vector<char> passive(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  const double scale = c.cwiseAbs().maxCoeff() + 1e-300;
  for (Eigen::Index outer = 0; outer < 3 * n; ++outer) {
    const Eigen::VectorXd grad = c - G * w;
    Eigen::Index j = -1;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!passive[static_cast<std::size_t>(i)] && grad[i] > tolerance * scale && (j < 0 || grad[i] > grad[j])) j = i;
    if (j < 0) return w;
    passive[static_cast<std::size_t>(j)] = 1;
    Eigen::VectorXd s = solve_passive(G, c, passive);
    for (Eigen::Index inner = 0; inner <= n; ++inner) {
      double alpha = 2;
      for (Eigen::Index i = 0; i < n; ++i)
        if (passive[static_cast<std::size_t>(i)] && s[i] <= 0) alpha = std::min(alpha, w[i] / (w[i] - s[i]));
      if (alpha > 1) break;  // s is feasible
      w += alpha * (s - w);
      for (Eigen::Index i = 0; i < n; ++i)
        if (passive[static_cast<std::size_t>(i)] && w[i] <= 0) {
          passive[static_cast<std::size_t>(i)] = 0;
          w[i] = 0;
        }
      s = solve_passive(G, c, passive);
    }
    w = s;
  }
  throw SolverError("nnls: no convergence in " + std::to_string(3 * n) + " steps");
}

}  // namespace mnk::skeleton
