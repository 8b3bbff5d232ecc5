// Reproducible synthetic manifolds (Swiss roll, S-curve) for tests and benchmarks. Random
// numbers come straight from std::mt19937_64's bits, because the std distributions differ
// between standard libraries.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/QR>

#include "manifold/dense_types.h"

namespace mnk::test {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  // Standard normal (Box-Muller).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::mt19937_64 engine_;
};

struct ManifoldSample {
  RowMatrix X;       // N by 3 points, noise included
  RowMatrix clean;   // N by 3 points on the manifold
  RowMatrix truth;   // N by 2 isometric coordinates (arc length, height)
};

// Swiss roll: t = 1.5 pi (1 + 2u), height 21 v, point (t cos t, height, t sin t); the first
// true coordinate is the arc length of the spiral, so the roll is isometric to the rectangle.
inline ManifoldSample swiss_roll(int N, double noise, std::uint64_t seed) {
  Rng rng(seed);
  ManifoldSample s{RowMatrix(N, 3), RowMatrix(N, 3), RowMatrix(N, 2)};
  for (int i = 0; i < N; ++i) {
    const double t = 1.5 * M_PI * (1.0 + 2.0 * rng.uniform());
    const double h = 21.0 * rng.uniform();
    s.clean.row(i) << t * std::cos(t), h, t * std::sin(t);
    s.truth.row(i) << 0.5 * (t * std::sqrt(1.0 + t * t) + std::asinh(t)), h;
  }
  for (int i = 0; i < N; ++i)
    for (int c = 0; c < 3; ++c) s.X(i, c) = s.clean(i, c) + noise * rng.normal();
  return s;
}

// S-curve: t = 3 pi (u - 1/2), height 2 v, point (sin t, height, sign(t) (cos t - 1)); unit speed
// in t, so (t, height) are isometric coordinates.
inline ManifoldSample s_curve(int N, double noise, std::uint64_t seed) {
  Rng rng(seed);
  ManifoldSample s{RowMatrix(N, 3), RowMatrix(N, 3), RowMatrix(N, 2)};
  for (int i = 0; i < N; ++i) {
    const double t = 3.0 * M_PI * (rng.uniform() - 0.5);
    const double h = 2.0 * rng.uniform();
    s.clean.row(i) << std::sin(t), h, (t < 0 ? -1.0 : 1.0) * (std::cos(t) - 1.0);
    s.truth.row(i) << t, h;
  }
  for (int i = 0; i < N; ++i)
    for (int c = 0; c < 3; ++c) s.X(i, c) = s.clean(i, c) + noise * rng.normal();
  return s;
}

// Lifts 3-D points isometrically into R^n (n >= 3) by a fixed random orthonormal 3-frame.
inline RowMatrix embed(const RowMatrix& P, int n, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd G(n, P.cols());
  for (Eigen::Index i = 0; i < G.size(); ++i) G.data()[i] = rng.normal();
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(G).householderQ() * Eigen::MatrixXd::Identity(n, P.cols());
  return P * Q.transpose();
}

}  // namespace mnk::test
