#include "reparam/piecewise_rbf.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::reparam {

Standardizer Standardizer::of(const Eigen::Ref<const RowMatrix>& U) {
  Standardizer s;
  const double N = static_cast<double>(U.rows());
  s.mean = U.colwise().mean();
  s.sd = ((U.rowwise() - s.mean).colwise().squaredNorm() / N).cwiseSqrt();
  for (Eigen::Index j = 0; j < U.cols(); ++j)
    if (!(s.sd[j] > 1e-12 * std::max(1.0, std::abs(s.mean[j]))))
      throw InvalidInputError("body-size item " + std::to_string(j) + " is constant over the samples (" +
                              std::to_string(s.mean[j]) + "); it cannot be standardized");
  return s;
}

RowMatrix Standardizer::apply(const Eigen::Ref<const RowMatrix>& U) const {
  return (U.rowwise() - mean).array().rowwise() / sd.array();
}

RbfProblem RbfProblem::make(const Eigen::Ref<const RowMatrix>& U, const Eigen::Ref<const RowMatrix>& S,
                            const Eigen::Ref<const IndexMatrix>& neighbors) {
  const Eigen::Index N = U.rows();
  if (N < 2 || U.cols() < 1) throw InvalidInputError("body sizes must be N >= 2 rows of p >= 1 items");
  if (S.rows() != N || S.cols() < 1)
    throw InvalidInputError("shape parameters have " + std::to_string(S.rows()) + " rows, body sizes " + std::to_string(N));
  if (neighbors.rows() != N || neighbors.cols() < 2)
    throw InvalidInputError("local spaces must be N = " + std::to_string(N) + " rows of k >= 2 sample indices");
  require_finite(U, "body sizes");
  require_finite(S, "shape parameters");
  for (Eigen::Index i = 0; i < N; ++i) {
    if (neighbors(i, 0) != i)
      throw InvalidInputError("local space " + std::to_string(i) + " must start with sample " + std::to_string(i));
    for (Eigen::Index j = 0; j < neighbors.cols(); ++j)
      if (neighbors(i, j) < 0 || neighbors(i, j) >= N)
        throw InvalidInputError("local space " + std::to_string(i) + " names sample " + std::to_string(neighbors(i, j)) +
                                " outside [0, " + std::to_string(N) + ")");
  }
  RbfProblem p;
  p.standardizer = Standardizer::of(U);
  p.Z = p.standardizer.apply(U);
  p.S = S;
  p.neighbors = neighbors;
  return p;
}

Eigen::MatrixXd RbfProblem::distances(int i) const {
  RowMatrix C(neighbors.cols(), Z.cols());
  for (Eigen::Index j = 0; j < neighbors.cols(); ++j) C.row(j) = Z.row(neighbors(i, j));
  return pairwise_distances(C);
}

Eigen::MatrixXd RbfProblem::values(int i) const {
  Eigen::MatrixXd F(neighbors.cols(), S.cols());
  for (Eigen::Index j = 0; j < neighbors.cols(); ++j) F.row(j) = S.row(neighbors(i, j)) - S.row(i);
  return F;
}

PiecewiseRbf PiecewiseRbf::fit(RbfProblem problem, RbfKernel kernel, double sigma, double condition_limit) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) throw InvalidInputError("sigma = " + std::to_string(sigma) + " must be positive");
  if (!(condition_limit >= 1.0)) throw InvalidInputError("the condition limit must be >= 1");
  PiecewiseRbf f;
  f.kernel_ = kernel;
  f.sigma_ = sigma;
  const int N = static_cast<int>(problem.Z.rows());
  const Eigen::Index k = problem.neighbors.cols(), m = problem.S.cols();
  RowMatrix W(k, m * N);
  int bad = 0, first_bad = -1;
  double first_cond = 0.0, loocv = 0.0;
  for (int i = 0; i < N; ++i) {
    const LocalRbfSolution sol = solve_local_rbf(rbf_matrix(problem.distances(i), kernel, sigma), problem.values(i));
    f.max_condition_ = std::max(f.max_condition_, sol.condition);
    if (!(sol.condition <= condition_limit)) {
      if (bad++ == 0) first_bad = i, first_cond = sol.condition;
      continue;
    }
    loocv += sol.loocv;
    W.middleCols(static_cast<Eigen::Index>(i) * m, m) = sol.W;
  }
  if (bad > 0)
    throw SolverError(std::string("RBF matrix of local space ") + std::to_string(first_bad) + " is ill-conditioned (" +
                      kernel_name(kernel) + ", sigma = " + std::to_string(sigma) + ": condition " +
                      std::to_string(first_cond) + " > limit " + std::to_string(condition_limit) + "; " +
                      std::to_string(bad) + " of " + std::to_string(N) +
                      " local spaces exceed it); pick sigma or kernel from a sweep, or check for repeated body sizes");
  f.W_ = std::move(W);
  f.mean_loocv_ = loocv / N;
  f.index_ = manifold::PointIndex(problem.Z);
  f.problem_ = std::move(problem);
  return f;
}

PiecewiseRbf PiecewiseRbf::from_state(State st) {
  const RbfProblem& p = st.problem;
  const Eigen::Index n = p.Z.rows(), k = p.neighbors.cols(), m = p.S.cols();
  if (n < 2 || p.S.rows() != n || p.neighbors.rows() != n || st.W.rows() != k || st.W.cols() != m * n ||
      p.standardizer.mean.size() != p.Z.cols() || p.standardizer.sd.size() != p.Z.cols())
    throw InvalidInputError("RBF map state has inconsistent shapes");
  if (!p.Z.allFinite() || !p.S.allFinite() || !st.W.allFinite() || !(st.sigma > 0) ||
      !(p.standardizer.sd.array() > 0).all())
    throw InvalidInputError("RBF map state has non-finite or non-positive values");
  if ((p.neighbors.array() < 0).any() || (p.neighbors.array() >= n).any())
    throw InvalidInputError("RBF map state has a neighbour index out of range");
  PiecewiseRbf f;
  f.kernel_ = st.kernel;
  f.sigma_ = st.sigma;
  f.W_ = std::move(st.W);
  f.max_condition_ = st.max_condition;
  f.mean_loocv_ = st.mean_loocv;
  f.index_ = manifold::PointIndex(st.problem.Z);
  f.problem_ = std::move(st.problem);
  return f;
}

Eigen::RowVectorXd PiecewiseRbf::standardize(const Eigen::Ref<const Eigen::VectorXd>& u) const {
  const Eigen::Index p = problem_.Z.cols();
  if (u.size() != p)
    throw InvalidInputError("got " + std::to_string(u.size()) + " body sizes, the map was fitted with " + std::to_string(p));
  for (Eigen::Index j = 0; j < p; ++j)
    if (!std::isfinite(u[j])) throw InvalidInputError("body size " + std::to_string(j) + " is not finite");
  return (u.transpose() - problem_.standardizer.mean).array() / problem_.standardizer.sd.array();
}

Eigen::VectorXd PiecewiseRbf::psi(int i, const Eigen::RowVectorXd& z) const {
  const Eigen::Index m = problem_.S.cols(), k = problem_.neighbors.cols();
  const auto W = W_.middleCols(static_cast<Eigen::Index>(i) * m, m);
  Eigen::VectorXd s = problem_.S.row(i).transpose();
  for (Eigen::Index j = 0; j < k; ++j)
    s += rbf_value(kernel_, (z - problem_.Z.row(problem_.neighbors(i, j))).norm(), sigma_) * W.row(j).transpose();
  return s;
}

Eigen::VectorXd PiecewiseRbf::evaluate_in(int i, const Eigen::Ref<const Eigen::VectorXd>& u) const {
  if (i < 0 || i >= problem_.Z.rows())
    throw InvalidInputError("local space " + std::to_string(i) + " is out of range [0, " + std::to_string(problem_.Z.rows()) + ")");
  return psi(i, standardize(u));
}

Eigen::VectorXd PiecewiseRbf::evaluate(const Eigen::Ref<const Eigen::VectorXd>& u, int* local_space) const {
  const Eigen::RowVectorXd z = standardize(u);
  const int i = index_.nearest(z.data());
  if (local_space) *local_space = i;
  if (z == problem_.Z.row(i)) return problem_.S.row(i).transpose();  // psi_i(u_i) = s_i exactly (footnote 2)
  return psi(i, z);
}

}  // namespace mnk::reparam
