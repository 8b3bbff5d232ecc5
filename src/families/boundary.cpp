#include "families/boundary.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "families/distributions.h"

namespace mnk::families {

double percentile_value(double mean, double sd, double percent) {
  if (!(percent > 0 && percent < 100)) throw InvalidInputError("percentile " + std::to_string(percent) + " is not in (0, 100)");
  return mean + normal_quantile(percent / 100.0) * sd;
}

namespace {

void check_request(const std::vector<int>& key_items, double accommodation, bool diagonals) {
  if (key_items.empty()) throw InvalidInputError("a boundary family needs at least one key item");
  if (!(accommodation > 0 && accommodation < 1))
    throw InvalidInputError("accommodation " + std::to_string(accommodation) + " is not in (0, 1)");
  if (diagonals && key_items.size() > 8) throw InvalidInputError("diagonal points need at most 8 key items (2^k points)");
}

// The axis and diagonal points of the ellipsoid of f.key with radius f.radius.
void add_points(BoundaryFamily& f, bool diagonals) {
  const auto k = static_cast<int>(f.key.mean.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(f.key.cov);
  if (es.info() != Eigen::Success || !(es.eigenvalues().minCoeff() > 0))
    throw SolverError("the key items' covariance is not positive definite (items collinear or constant)");
  // Decreasing variance; reproducible signs.
  Eigen::MatrixXd axes(k, k);
  Eigen::VectorXd sd(k);
  for (int i = 0; i < k; ++i) {
    Eigen::VectorXd e = es.eigenvectors().col(k - 1 - i);
    Eigen::Index big = 0;
    e.cwiseAbs().maxCoeff(&big);
    if (e[big] < 0) e = -e;
    axes.col(i) = e;
    sd[i] = std::sqrt(es.eigenvalues()[k - 1 - i]);
  }
  for (int i = 0; i < k; ++i)
    for (int s : {+1, -1})
      f.points.push_back({"axis" + std::to_string(i + 1) + (s > 0 ? "+" : "-"),
                          f.key.mean + s * f.radius * sd[i] * axes.col(i)});
  if (diagonals)
    for (int mask = 0; mask < (1 << k); ++mask) {
      Eigen::VectorXd z(k);
      std::string name = "diag";
      for (int i = 0; i < k; ++i) {
        const bool plus = !(mask & (1 << (k - 1 - i)));
        z[i] = plus ? 1 : -1;
        name += plus ? '+' : '-';
      }
      z *= f.radius / std::sqrt(static_cast<double>(k));  // on the ellipsoid: |z| = c
      f.points.push_back({name, f.key.mean + axes * sd.asDiagonal() * z});
    }
}

}  // namespace

BoundaryFamily boundary_family(const Gaussian& g, const std::vector<int>& key_items, double accommodation,
                               bool diagonals) {
  check_request(key_items, accommodation, diagonals);
  BoundaryFamily f;
  f.key = marginal(g, key_items);
  f.radius = std::sqrt(chi_square_quantile(static_cast<int>(key_items.size()), accommodation));
  add_points(f, diagonals);
  return f;
}

BoundaryFamily boundary_family_of_people(const Eigen::MatrixXd& people, const std::vector<int>& key_items,
                                         double accommodation, bool diagonals) {
  check_request(key_items, accommodation, diagonals);
  for (std::size_t j = 0; j < key_items.size(); ++j) {
    if (key_items[j] < 0 || key_items[j] >= people.cols())
      throw InvalidInputError("item index " + std::to_string(key_items[j]) + " out of [0, " + std::to_string(people.cols()) + ")");
    if (std::find(key_items.begin(), key_items.begin() + static_cast<std::ptrdiff_t>(j), key_items[j]) !=
        key_items.begin() + static_cast<std::ptrdiff_t>(j))
      throw InvalidInputError("item index " + std::to_string(key_items[j]) + " given twice");
  }
  Eigen::MatrixXd X(people.rows(), static_cast<Eigen::Index>(key_items.size()));
  for (std::size_t j = 0; j < key_items.size(); ++j) X.col(static_cast<Eigen::Index>(j)) = people.col(key_items[j]);
  BoundaryFamily f;
  f.radius = calibrated_radius(X, accommodation);
  f.key.mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd centred = X.rowwise() - f.key.mean.transpose();
  f.key.cov = centred.transpose() * centred / static_cast<double>(X.rows() - 1);
  add_points(f, diagonals);
  return f;
}

double calibrated_radius(const Eigen::MatrixXd& X, double accommodation) {
  if (!(accommodation > 0 && accommodation < 1))
    throw InvalidInputError("accommodation " + std::to_string(accommodation) + " is not in (0, 1)");
  const Eigen::Index n = X.rows(), k = X.cols();
  if (k < 1 || n <= k + 2)
    throw InvalidInputError("calibrating a radius in " + std::to_string(k) + " items needs more than " +
                            std::to_string(k + 2) + " people, got " + std::to_string(n));
  if (!X.allFinite()) throw InvalidInputError("the people's values contain NaN or infinity");
  const auto rank = static_cast<Eigen::Index>(std::ceil(accommodation * static_cast<double>(n + 1) - 1e-9));
  if (rank > n) {
    char message[200];
    std::snprintf(message, sizeof message,
                  "calibrating the accommodation %.4g%% needs at least %.0f people, got %lld (at most %.2f%% can be "
                  "calibrated on them)",
                  100 * accommodation, std::ceil(accommodation / (1 - accommodation) - 1e-9), static_cast<long long>(n),
                  std::floor(10000.0 * static_cast<double>(n) / static_cast<double>(n + 1)) / 100);
    throw InvalidInputError(message);
  }
  const Eigen::VectorXd mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd centred = X.rowwise() - mean.transpose();
  const Eigen::LDLT<Eigen::MatrixXd> scatter(centred.transpose() * centred);  // (n - 1) S
  if (scatter.info() != Eigen::Success || !(scatter.vectorD().minCoeff() > 0))
    throw SolverError("the people's covariance is not positive definite (items collinear or constant)");
  // Leave-one-out distance of person i in closed form (Sherman-Morrison on the scatter matrix):
  // with u = x_i - mean and q = u^T ((n - 1) S)^{-1} u, removing i moves the mean by -u / (n - 1)
  // and the scatter by -n/(n - 1) u u^T, so that
  // D_i^2 = (n / (n - 1))^2 (n - 2) q / (1 - n q / (n - 1)), increasing in q.
  const double nd = static_cast<double>(n);
  std::vector<double> d2(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::VectorXd u = centred.row(i).transpose();
    const double q = u.dot(scatter.solve(u));
    const double rest = 1 - nd * q / (nd - 1);
    d2[static_cast<std::size_t>(i)] = rest > 0 ? (nd / (nd - 1)) * (nd / (nd - 1)) * (nd - 2) * q / rest
                                               : std::numeric_limits<double>::infinity();
  }
  std::nth_element(d2.begin(), d2.begin() + (rank - 1), d2.end());
  return std::sqrt(d2[static_cast<std::size_t>(rank - 1)]);
}

double coverage(const BoundaryFamily& family, const Eigen::MatrixXd& X) {
  if (X.cols() != family.key.mean.size()) throw InvalidInputError("coverage: one column per key item is needed");
  if (X.rows() == 0) throw InvalidInputError("coverage: no people");
  const double c2 = family.radius * family.radius;
  Eigen::Index inside = 0;
  for (Eigen::Index r = 0; r < X.rows(); ++r) inside += mahalanobis_squared(family.key, X.row(r).transpose()) <= c2;
  return static_cast<double>(inside) / static_cast<double>(X.rows());
}

}  // namespace mnk::families
