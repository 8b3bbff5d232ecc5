#include "families/size_gaussian.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/splitmix64.h"

namespace mnk::families {

namespace {

void check_items(const std::vector<int>& items, Eigen::Index p) {
  std::set<int> seen;
  for (int i : items) {
    if (i < 0 || i >= p) throw InvalidInputError("item index " + std::to_string(i) + " out of [0, " + std::to_string(p) + ")");
    if (!seen.insert(i).second) throw InvalidInputError("item index " + std::to_string(i) + " given twice");
  }
}

std::vector<int> complement(const std::vector<int>& items, Eigen::Index p) {
  std::vector<int> rest;
  const std::set<int> in(items.begin(), items.end());
  for (int i = 0; i < p; ++i)
    if (!in.count(i)) rest.push_back(i);
  return rest;
}

Eigen::MatrixXd block(const Eigen::MatrixXd& M, const std::vector<int>& r, const std::vector<int>& c) {
  Eigen::MatrixXd B(r.size(), c.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = 0; j < c.size(); ++j) B(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = M(r[i], c[j]);
  return B;
}

Eigen::VectorXd part(const Eigen::VectorXd& v, const std::vector<int>& r) {
  Eigen::VectorXd out(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[r[i]];
  return out;
}

// A standard normal pair by Box-Muller from two uniforms in (0, 1].
double standard_normal(SplitMix64& rng, double& spare, bool& has_spare) {
  if (has_spare) {
    has_spare = false;
    return spare;
  }
  const double u1 = 0.5 - rng.centered_unit();  // (0, 1]
  const double u2 = 0.5 - rng.centered_unit();
  const double r = std::sqrt(-2 * std::log(u1)), t = 2 * M_PI * u2;
  spare = r * std::sin(t);
  has_spare = true;
  return r * std::cos(t);
}

}  // namespace

void check_gaussian(const Gaussian& g) {
  if (g.mean.size() == 0 || g.cov.rows() != g.mean.size() || g.cov.cols() != g.mean.size())
    throw InvalidInputError("a Gaussian needs p means and a p by p covariance");
  if (!g.mean.allFinite() || !g.cov.allFinite()) throw InvalidInputError("the Gaussian has non-finite values");
}

Gaussian marginal(const Gaussian& g, const std::vector<int>& items) {
  check_items(items, g.mean.size());
  return {part(g.mean, items), block(g.cov, items, items)};
}

Gaussian condition(const Gaussian& g, const std::vector<int>& items, const Eigen::VectorXd& values) {
  check_gaussian(g);
  check_items(items, g.mean.size());
  if (values.size() != static_cast<Eigen::Index>(items.size()) || !values.allFinite())
    throw InvalidInputError("one finite value per given item is needed");
  Gaussian out = g;
  if (items.empty()) return out;
  const std::vector<int> rest = complement(items, g.mean.size());
  const Eigen::LDLT<Eigen::MatrixXd> gg(block(g.cov, items, items));
  const Eigen::MatrixXd rg = block(g.cov, rest, items);
  const Eigen::VectorXd m = part(g.mean, rest) + rg * gg.solve(values - part(g.mean, items));
  const Eigen::MatrixXd c = block(g.cov, rest, rest) - rg * gg.solve(rg.transpose());
  out.cov.setZero();
  for (std::size_t i = 0; i < items.size(); ++i) out.mean[items[i]] = values[static_cast<Eigen::Index>(i)];
  for (std::size_t i = 0; i < rest.size(); ++i) {
    out.mean[rest[i]] = m[static_cast<Eigen::Index>(i)];
    for (std::size_t j = 0; j < rest.size(); ++j) out.cov(rest[i], rest[j]) = c(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }
  return out;
}

Gaussian with_marginals(const Gaussian& g, const std::vector<MarginalTarget>& targets) {
  check_gaussian(g);
  std::vector<int> t;
  for (const auto& m : targets) {
    if (!(std::isfinite(m.mean) && std::isfinite(m.sd) && m.sd > 0))
      throw InvalidInputError("target of item " + std::to_string(m.item) + ": mean must be finite and sd > 0");
    t.push_back(m.item);
  }
  check_items(t, g.mean.size());
  if (t.empty()) return g;
  for (int i : t)
    if (!(g.cov(i, i) > 0)) throw InvalidInputError("item " + std::to_string(i) + " has no variance to rescale");
  // New target block: same correlations, target sds; x_t' = m_t' + D (x_t - m_t).
  const auto k = static_cast<Eigen::Index>(t.size());
  Eigen::VectorXd new_mean_t(k), scale(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    new_mean_t[i] = targets[static_cast<std::size_t>(i)].mean;
    scale[i] = targets[static_cast<std::size_t>(i)].sd / std::sqrt(g.cov(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(i)]));
  }
  const Eigen::MatrixXd tt = block(g.cov, t, t);
  const Eigen::MatrixXd new_tt = scale.asDiagonal() * tt * scale.asDiagonal();
  // Others: x_o = m_o + B (x_t - m_t) + e, B = S_ot S_tt^{-1}, e independent of x_t.
  const std::vector<int> o = complement(t, g.mean.size());
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(tt);
  const Eigen::MatrixXd B = ldlt.solve(block(g.cov, t, o)).transpose();  // |o| by k
  const Eigen::MatrixXd residual = block(g.cov, o, o) - B * block(g.cov, t, o);
  const Eigen::VectorXd dm = new_mean_t - part(g.mean, t);
  const Eigen::VectorXd new_mean_o = part(g.mean, o) + B * dm;
  const Eigen::MatrixXd new_ot = B * new_tt;
  const Eigen::MatrixXd new_oo = residual + B * new_tt * B.transpose();
  Gaussian out = g;
  for (Eigen::Index i = 0; i < k; ++i) {
    out.mean[t[static_cast<std::size_t>(i)]] = new_mean_t[i];
    for (Eigen::Index j = 0; j < k; ++j) out.cov(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(j)]) = new_tt(i, j);
  }
  for (std::size_t i = 0; i < o.size(); ++i) {
    out.mean[o[i]] = new_mean_o[static_cast<Eigen::Index>(i)];
    for (std::size_t j = 0; j < o.size(); ++j) out.cov(o[i], o[j]) = new_oo(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    for (Eigen::Index j = 0; j < k; ++j) {
      out.cov(o[i], t[static_cast<std::size_t>(j)]) = new_ot(static_cast<Eigen::Index>(i), j);
      out.cov(t[static_cast<std::size_t>(j)], o[i]) = new_ot(static_cast<Eigen::Index>(i), j);
    }
  }
  return out;
}

Eigen::MatrixXd draw(const Gaussian& g, std::size_t n, uint64_t seed, const Eigen::VectorXd* lo,
                     const Eigen::VectorXd* hi, std::size_t* rejected) {
  check_gaussian(g);
  const Eigen::Index p = g.mean.size();
  if ((lo && lo->size() != p) || (hi && hi->size() != p)) throw InvalidInputError("range bounds need p values");
  // Symmetric square root: works for the semi-definite covariance of a conditioned Gaussian.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (g.cov + g.cov.transpose()));
  const Eigen::MatrixXd root =
      es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
  SplitMix64 rng(seed);
  double spare = 0;
  bool has_spare = false;
  Eigen::MatrixXd out(static_cast<Eigen::Index>(n), p);
  Eigen::VectorXd z(p);
  std::size_t redrawn = 0;
  for (std::size_t i = 0; i < n;) {
    for (Eigen::Index k = 0; k < p; ++k) z[k] = standard_normal(rng, spare, has_spare);
    const Eigen::VectorXd x = g.mean + root * z;
    const bool inside = (!lo || (x.array() >= lo->array()).all()) && (!hi || (x.array() <= hi->array()).all());
    if (!inside) {
      if (++redrawn > 1000 * (n + 1)) throw RangeError("fewer than 1 in 1000 draws fall inside the item ranges");
      continue;
    }
    out.row(static_cast<Eigen::Index>(i++)) = x.transpose();
  }
  if (rejected) *rejected = redrawn;
  return out;
}

double mahalanobis_squared(const Gaussian& g, const Eigen::VectorXd& x) {
  const Eigen::VectorXd d = x - g.mean;
  return d.dot(g.cov.ldlt().solve(d));
}

}  // namespace mnk::families
