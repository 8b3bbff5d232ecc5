#include "synth/gaussian_completion.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <thread>
#include <vector>

#include "core/error.h"
#include "manifold/dense_types.h"

namespace mnk::synth {
namespace {

// 500 people, 4 correlated items: u = A z + b.
Eigen::MatrixXd population() {
  std::mt19937_64 rng(7);
  auto gauss = [&] {  // Box-Muller from raw engine bits: the same on every standard library
    const double a = (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
    const double b = (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
    return std::sqrt(-2 * std::log(a)) * std::cos(2 * M_PI * b);
  };
  Eigen::Matrix4d A;
  A << 60, 0, 0, 0, 30, 20, 0, 0, 10, -5, 15, 0, 2, 3, 1, 4;
  Eigen::MatrixXd U(500, 4);
  for (int i = 0; i < 500; ++i) {
    Eigen::Vector4d z(gauss(), gauss(), gauss(), gauss());
    U.row(i) = (A * z + Eigen::Vector4d(1700, 900, 500, 80)).transpose();
  }
  return U;
}

TEST(GaussianCompletion, EqualsOrdinaryLeastSquaresWithoutRidge) {
  const Eigen::MatrixXd U = population();
  const GaussianCompletion g(U, 0.0);
  // OLS of items 1 and 3 on items 0 and 2 with an intercept.
  Eigen::MatrixXd X(U.rows(), 3);
  X << Eigen::VectorXd::Ones(U.rows()), U.col(0), U.col(2);
  Eigen::MatrixXd Y(U.rows(), 2);
  Y << U.col(1), U.col(3);
  const Eigen::MatrixXd beta = X.colPivHouseholderQr().solve(Y);
  const Eigen::Vector3d x(1, 1750, 520);
  const Eigen::VectorXd full = g.complete({0, 2}, Eigen::Vector2d(1750, 520));
  EXPECT_DOUBLE_EQ(full[0], 1750);
  EXPECT_DOUBLE_EQ(full[2], 520);
  EXPECT_NEAR(full[1], x.dot(beta.col(0)), 1e-8);
  EXPECT_NEAR(full[3], x.dot(beta.col(1)), 1e-8);
}

TEST(GaussianCompletion, NothingGivenGivesTheMeanAndConditioningShrinksSpread) {
  const Eigen::MatrixXd U = population();
  const GaussianCompletion g(U);
  EXPECT_LT((g.complete({}, Eigen::VectorXd()) - g.mean()).norm(), 1e-12);
  const Eigen::VectorXd prior = g.conditional_sd({});
  const Eigen::VectorXd post = g.conditional_sd({0});
  EXPECT_EQ(post[0], 0.0);
  EXPECT_LT(post[1], prior[1]);  // item 1 is correlated with item 0
}

TEST(GaussianCompletion, RejectsBadInput) {
  const Eigen::MatrixXd U = population();
  const GaussianCompletion g(U);
  EXPECT_THROW(g.complete({0, 0}, Eigen::Vector2d(1, 2)), InvalidInputError);
  EXPECT_THROW(g.complete({9}, Eigen::VectorXd::Ones(1)), InvalidInputError);
  EXPECT_THROW(g.complete({0}, Eigen::VectorXd::Constant(1, NAN)), InvalidInputError);
  EXPECT_THROW(g.complete({0, 1}, Eigen::VectorXd::Ones(1)), InvalidInputError);
  EXPECT_THROW(GaussianCompletion(U.topRows(3)), InvalidInputError);
  Eigen::MatrixXd constant = U;
  constant.col(2).setConstant(5.0);
  EXPECT_THROW(GaussianCompletion{constant}, InvalidInputError);
}

// The moments are computed at the first use: racing first uses from several threads all get the
// values one serial use gets, and the shared values are the population's (no copy made).
TEST(GaussianCompletion, ConcurrentFirstUsesGiveTheSerialValues) {
  const RowMatrix U = population();
  const GaussianCompletion serial(U);
  const Eigen::VectorXd expected = serial.complete({0, 2}, Eigen::Vector2d(1750, 520));
  const SharedMatrix<RowMatrix> shared = U;
  for (int round = 0; round < 5; ++round) {
    const GaussianCompletion g(shared);
    std::vector<Eigen::VectorXd> got(4);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < got.size(); ++t)
      threads.emplace_back([&, t] { got[t] = g.complete({0, 2}, Eigen::Vector2d(1750, 520)); });
    for (auto& t : threads) t.join();
    for (const auto& v : got) EXPECT_TRUE(v == expected);
    EXPECT_TRUE(g.covariance() == serial.covariance());
  }
}

}  // namespace
}  // namespace mnk::synth
