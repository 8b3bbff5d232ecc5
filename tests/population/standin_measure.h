// A stand-in for the tape in the population builder's tests: each ANSUR II item is a different
// smooth functional of the body, in mm-like magnitudes, so that a build runs in seconds and its
// records still differ from body to body.
#pragma once

#include <Eigen/Core>

#include "mesh/tri_mesh.h"
#include "population/ansur_items.h"

namespace mnk::test {

inline Eigen::VectorXd standin_measure(const MatrixX3d& V) {
  const auto m = static_cast<Eigen::Index>(population::ansur_items().size());
  Eigen::VectorXd f(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index a = (i * 997) % V.rows(), b = (i * 7919 + 13) % V.rows();
    f[i] = 1000.0 * (V.row(a) - V.row(b)).norm() + 100.0 * V(a, 1);
  }
  return f;
}

}  // namespace mnk::test
