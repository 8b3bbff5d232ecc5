// A synthetic reparameterization problem: body sizes u in R^3, shape parameters s = g(u) in R^2
// for a smooth g, local spaces from the nearest neighbours of the body sizes.
#pragma once

#include "manifold/knn.h"
#include "reparam/piecewise_rbf.h"
#include "support/synthetic_manifolds.h"

namespace mnk::reparam::testdata {

inline Eigen::Vector2d smooth_map(const Eigen::RowVectorXd& u) {
  return {std::sin(0.8 * u[0]) + 0.3 * u[1] * u[2], std::cos(0.5 * u[1]) - 0.2 * u[0] + 0.1 * u[2] * u[2]};
}

struct Data {
  RowMatrix U, S;
  IndexMatrix neighbors;
};

// Body sizes in raw "units" (item j scaled by unit[j]) so that standardization matters.
inline Data make(int N, int k, std::uint64_t seed) {
  test::Rng rng(seed);
  Data d{RowMatrix(N, 3), RowMatrix(N, 2), IndexMatrix()};
  const double unit[3] = {170.0, 35.0, 0.8};
  for (int i = 0; i < N; ++i) {
    Eigen::RowVector3d z(rng.normal(), rng.normal(), rng.normal());
    d.S.row(i) = smooth_map(z).transpose();
    for (int j = 0; j < 3; ++j) d.U(i, j) = unit[j] * (3.0 + z[j]);
  }
  const RowMatrix Z = Standardizer::of(d.U).apply(d.U);
  d.neighbors = manifold::knn_exact(Z, k);
  return d;
}

}  // namespace mnk::reparam::testdata
