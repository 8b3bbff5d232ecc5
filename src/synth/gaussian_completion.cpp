#include "synth/gaussian_completion.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::synth {

namespace {

std::vector<int> missing_items(const std::vector<int>& given, Eigen::Index p) {
  std::vector<char> is_given(static_cast<std::size_t>(p), 0);
  for (int g : given) {
    if (g < 0 || g >= p)
      throw InvalidInputError("item index " + std::to_string(g) + " outside [0, " + std::to_string(p) + ")");
    if (is_given[g]) throw InvalidInputError("item index " + std::to_string(g) + " is given twice");
    is_given[g] = 1;
  }
  std::vector<int> missing;
  for (Eigen::Index i = 0; i < p; ++i)
    if (!is_given[i]) missing.push_back(static_cast<int>(i));
  return missing;
}

Eigen::MatrixXd gather(const Eigen::MatrixXd& S, const std::vector<int>& rows, const std::vector<int>& cols) {
  Eigen::MatrixXd out(rows.size(), cols.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < cols.size(); ++c) out(r, c) = S(rows[r], cols[c]);
  return out;
}

}  // namespace

GaussianCompletion::GaussianCompletion(SharedMatrix<Values> U,
                                       double ridge)
    : U_(std::move(U)), ridge_(ridge) {
  if (U_.rows() <= U_.cols())
    throw InvalidInputError("a Gaussian over " + std::to_string(U_.cols()) + " items needs more than " +
                            std::to_string(U_.cols()) + " people, got " + std::to_string(U_.rows()));
  if (!U_.allFinite()) throw InvalidInputError("population values contain NaN or infinity");
  if (!(ridge >= 0)) throw InvalidInputError("ridge must be >= 0");
  // What the variance check of moments() finds, without its temporaries: a constant item.
  for (Eigen::Index i = 0; i < U_.cols(); ++i)
    if ((U_.col(i).array() == U_(0, i)).all()) throw InvalidInputError("item " + std::to_string(i) + " has no variance");
}

const GaussianCompletion::Moments& GaussianCompletion::moments() const {
  return moments_.get([&] {
    // Column-major, as the values were always summed: the same bits as before it was lazy.
    const Eigen::MatrixXd U = U_;
    auto m = std::make_unique<Moments>();
    m->mean = U.colwise().mean().transpose();
    const Eigen::MatrixXd centred = U.rowwise() - m->mean.transpose();
    m->cov = centred.transpose() * centred / static_cast<double>(U.rows() - 1);
    for (Eigen::Index i = 0; i < m->cov.rows(); ++i) {
      if (!(m->cov(i, i) > 0)) throw InvalidInputError("item " + std::to_string(i) + " has no variance");
      m->cov(i, i) *= 1.0 + ridge_;
    }
    return m;
  });
}

Eigen::VectorXd GaussianCompletion::complete(const std::vector<int>& given, const Eigen::VectorXd& values) const {
  if (values.size() != static_cast<Eigen::Index>(given.size()))
    throw InvalidInputError("given " + std::to_string(given.size()) + " items but " +
                            std::to_string(values.size()) + " values");
  if (!values.allFinite()) throw InvalidInputError("a given value is NaN or infinite");
  const std::vector<int> missing = missing_items(given, item_count());
  const Moments& mo = moments();
  const Eigen::VectorXd& mean = mo.mean;
  const Eigen::MatrixXd& cov = mo.cov;
  Eigen::VectorXd out = mean;
  for (std::size_t k = 0; k < given.size(); ++k) out[given[k]] = values[k];
  if (given.empty() || missing.empty()) return out;
  Eigen::VectorXd dev(given.size());
  for (std::size_t k = 0; k < given.size(); ++k) dev[k] = values[k] - mean[given[k]];
  const Eigen::LDLT<Eigen::MatrixXd> Sgg(gather(cov, given, given));
  if (Sgg.info() != Eigen::Success || !Sgg.isPositive())
    throw SolverError("the covariance of the given items is singular");
  const Eigen::VectorXd cond = gather(cov, missing, given) * Sgg.solve(dev);
  for (std::size_t k = 0; k < missing.size(); ++k) out[missing[k]] += cond[k];
  return out;
}

Eigen::VectorXd GaussianCompletion::conditional_sd(const std::vector<int>& given) const {
  const std::vector<int> missing = missing_items(given, item_count());
  const Eigen::MatrixXd& cov = moments().cov;
  Eigen::VectorXd sd = Eigen::VectorXd::Zero(item_count());
  if (given.empty()) return cov.diagonal().cwiseSqrt();
  const Eigen::LDLT<Eigen::MatrixXd> Sgg(gather(cov, given, given));
  const Eigen::MatrixXd Smg = gather(cov, missing, given);
  const Eigen::MatrixXd reduced = gather(cov, missing, missing) - Smg * Sgg.solve(Smg.transpose());
  for (std::size_t k = 0; k < missing.size(); ++k) sd[missing[k]] = std::sqrt(std::max(0.0, reduced(k, k)));
  return sd;
}

}  // namespace mnk::synth
