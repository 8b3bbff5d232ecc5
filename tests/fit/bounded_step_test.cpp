#include "fit/bounded_step.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "core/error.h"

namespace mnk::fit {
namespace {

double model_value(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::VectorXd& d) {
  return 0.5 * d.dot(H * d) + g.dot(d);
}

TEST(BoundedStep, UnconstrainedIsTheNewtonStep) {
  Eigen::MatrixXd H(2, 2);
  H << 4, 1, 1, 3;
  Eigen::VectorXd g(2);
  g << 1, -2;
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  const Eigen::VectorXd big = Eigen::VectorXd::Constant(2, 100);
  const Eigen::VectorXd d = bounded_quadratic_step(H, g, x, -big, big);
  EXPECT_LT((d - H.llt().solve(-g)).norm(), 1e-12);
}

// Against a brute-force grid search of the box on random 2-D problems.
TEST(BoundedStep, MatchesBruteForceOnRandomBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd A(2, 2);
    A << u(rng), u(rng), u(rng), u(rng);
    const Eigen::MatrixXd H = A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(2, 2);
    const Eigen::VectorXd g = Eigen::VectorXd::NullaryExpr(2, [&] { return 2 * u(rng); });
    const Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
    const Eigen::VectorXd lo = Eigen::VectorXd::Constant(2, -0.5), hi = Eigen::VectorXd::Constant(2, 0.3);
    const Eigen::VectorXd d = bounded_quadratic_step(H, g, x, lo, hi);
    ASSERT_TRUE((d.array() >= lo.array() - 1e-12).all() && (d.array() <= hi.array() + 1e-12).all());
    double best = 1e300;
    for (int i = 0; i <= 400; ++i)
      for (int j = 0; j <= 400; ++j) {
        Eigen::VectorXd p(2);
        p << -0.5 + 0.8 * i / 400.0, -0.5 + 0.8 * j / 400.0;
        best = std::min(best, model_value(H, g, p));
      }
    EXPECT_LE(model_value(H, g, d), best + 1e-6) << "trial " << trial;
  }
}

TEST(BoundedStep, RejectsBadInput) {
  const Eigen::MatrixXd H = -Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(2), one = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(bounded_quadratic_step(H, one, v, -one, one), SolverError);
  EXPECT_THROW(bounded_quadratic_step(Eigen::MatrixXd::Identity(3, 3), one, v, -one, one), InvalidInputError);
}

}  // namespace
}  // namespace mnk::fit
