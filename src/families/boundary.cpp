#include "families/boundary.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/error.h"
#include "families/distributions.h"

namespace mnk::families {

double percentile_value(double mean, double sd, double percent) {
  if (!(percent > 0 && percent < 100)) throw InvalidInputError("percentile " + std::to_string(percent) + " is not in (0, 100)");
  return mean + normal_quantile(percent / 100.0) * sd;
}

BoundaryFamily boundary_family(const Gaussian& g, const std::vector<int>& key_items, double accommodation,
                               bool diagonals) {
  if (key_items.empty()) throw InvalidInputError("a boundary family needs at least one key item");
  if (!(accommodation > 0 && accommodation < 1))
    throw InvalidInputError("accommodation " + std::to_string(accommodation) + " is not in (0, 1)");
  if (diagonals && key_items.size() > 8) throw InvalidInputError("diagonal points need at most 8 key items (2^k points)");
  BoundaryFamily f;
  f.key = marginal(g, key_items);
  const auto k = static_cast<int>(key_items.size());
  f.radius = std::sqrt(chi_square_quantile(k, accommodation));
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
  return f;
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
