#include "synth/convex_weights.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace mnk::synth {
namespace {

TEST(ConvexWeights, WeightsOnTheSimplexAreKept) {
  Eigen::VectorXd w(4);
  w << 0.1, 0.2, 0.3, 0.4;
  EXPECT_TRUE(project_to_simplex(w).isApprox(w, 1e-15));
}

TEST(ConvexWeights, ExtrapolatingWeightsBecomeTheNearestConvexOnes) {
  Eigen::VectorXd w(3);
  w << 1.5, -0.7, 0.2;  // sums to 1, one negative
  const Eigen::VectorXd x = project_to_simplex(w);
  // By hand: keeping the two positive entries needs tau = (1.5 + 0.2 - 1) / 2 = 0.35, which
  // would make 0.2 negative; keeping only the first needs tau = 0.5: (1, 0, 0).
  EXPECT_DOUBLE_EQ(x[0], 1.0);
  EXPECT_DOUBLE_EQ(x[1], 0.0);
  EXPECT_DOUBLE_EQ(x[2], 0.0);
  Eigen::VectorXd v(3);
  v << 0.6, -0.2, 0.6;
  const Eigen::VectorXd y = project_to_simplex(v);
  EXPECT_NEAR(y[0], 0.5, 1e-15);
  EXPECT_NEAR(y[1], 0.0, 1e-15);
  EXPECT_NEAR(y[2], 0.5, 1e-15);
  EXPECT_TRUE((y.array() >= 0).all());
  EXPECT_NEAR(y.sum(), 1.0, 1e-15);
}

TEST(ConvexWeights, BadInput) {
  EXPECT_THROW(project_to_simplex(Eigen::VectorXd()), InvalidInputError);
  Eigen::VectorXd w(2);
  w << 0.5, std::nan("");
  EXPECT_THROW(project_to_simplex(w), InvalidInputError);
}

}  // namespace
}  // namespace mnk::synth
