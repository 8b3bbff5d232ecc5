#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "families/boundary.h"
#include "families/distributions.h"
#include "families/size_gaussian.h"

namespace mnk::families {
namespace {

// A 4-item Gaussian with strong correlations, on the scale of body sizes (mm).
Gaussian body_like() {
  Gaussian g;
  g.mean = Eigen::Vector4d(1650, 950, 420, 70);
  const Eigen::Vector4d sd(65, 70, 22, 12);
  Eigen::Matrix4d r;
  r << 1, 0.45, 0.8, 0.5,  //
      0.45, 1, 0.35, 0.85,  //
      0.8, 0.35, 1, 0.4,    //
      0.5, 0.85, 0.4, 1;
  g.cov = sd.asDiagonal() * r * sd.asDiagonal();
  return g;
}

TEST(Distributions, QuantilesMatchTabulatedValues) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-10);
  EXPECT_NEAR(normal_quantile(0.05), -1.6448536269514722, 1e-10);
  EXPECT_NEAR(chi_square_quantile(1, 0.95), 3.841458820694124, 1e-9);
  EXPECT_NEAR(chi_square_quantile(2, 0.90), -2 * std::log(0.10), 1e-9);  // closed form for k = 2
  EXPECT_NEAR(chi_square_quantile(3, 0.99), 11.344866730144373, 1e-8);
  EXPECT_NEAR(chi_square_quantile(10, 0.5), 9.341817765591966, 1e-8);
  EXPECT_THROW(normal_quantile(1.0), InvalidInputError);
  EXPECT_THROW(chi_square_quantile(0, 0.5), InvalidInputError);
}

TEST(Boundary, OneItemFamilyIsTheTwoSidedPercentiles) {
  const Gaussian g = body_like();
  const BoundaryFamily f = boundary_family(g, {0}, 0.90, false);
  ASSERT_EQ(f.points.size(), 2u);
  EXPECT_NEAR(f.points[0].values[0], percentile_value(1650, 65, 95), 1e-6);
  EXPECT_NEAR(f.points[1].values[0], percentile_value(1650, 65, 5), 1e-6);
}

TEST(Boundary, PointsLieOnTheEllipsoid) {
  const BoundaryFamily f = boundary_family(body_like(), {0, 1, 3}, 0.95, true);
  EXPECT_EQ(f.points.size(), 6u + 8u);
  for (const auto& p : f.points) EXPECT_NEAR(std::sqrt(mahalanobis_squared(f.key, p.values)), f.radius, 1e-9) << p.name;
  EXPECT_EQ(f.points[0].name, "axis1+");
  EXPECT_EQ(f.points.back().name, "diag---");
}

// The share of a Gaussian population inside the family's ellipsoid is the accommodation level
// (the chi-square law): checked on 200,000 draws, where the binomial sd is below 0.07 points.
TEST(Boundary, CoverageOfASyntheticGaussianIsTheAccommodationLevel) {
  const Gaussian g = body_like();
  const Eigen::MatrixXd people = draw(g, 200000, 7);
  for (const std::vector<int>& key : {std::vector<int>{0, 1}, std::vector<int>{0, 1, 2, 3}})
    for (double level : {0.90, 0.95, 0.99}) {
      const BoundaryFamily f = boundary_family(g, key, level, false);
      Eigen::MatrixXd X(people.rows(), static_cast<Eigen::Index>(key.size()));
      for (std::size_t k = 0; k < key.size(); ++k) X.col(static_cast<Eigen::Index>(k)) = people.col(key[k]);
      EXPECT_NEAR(coverage(f, X), level, 0.003) << key.size() << " items at " << level;
    }
}

TEST(Boundary, BadRequestsAreRefused) {
  EXPECT_THROW(boundary_family(body_like(), {}, 0.9, false), InvalidInputError);
  EXPECT_THROW(boundary_family(body_like(), {0}, 1.0, false), InvalidInputError);
  EXPECT_THROW(boundary_family(body_like(), {0, 0}, 0.9, false), InvalidInputError);
  EXPECT_THROW(boundary_family(body_like(), {7}, 0.9, false), InvalidInputError);
  EXPECT_THROW(percentile_value(0, 1, 100), InvalidInputError);
}

void expect_statistics(const Eigen::MatrixXd& X, const Gaussian& g) {
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const Eigen::MatrixXd c = X.rowwise() - mean;
  const Eigen::MatrixXd cov = c.transpose() * c / static_cast<double>(X.rows() - 1);
  for (Eigen::Index i = 0; i < g.mean.size(); ++i) {
    EXPECT_NEAR(mean[i], g.mean[i], 0.02 * std::abs(g.mean[i])) << i;
    EXPECT_NEAR(std::sqrt(cov(i, i)), std::sqrt(g.cov(i, i)), 0.02 * std::sqrt(g.cov(i, i))) << i;
    for (Eigen::Index j = 0; j < i; ++j)
      EXPECT_NEAR(cov(i, j) / std::sqrt(cov(i, i) * cov(j, j)), g.cov(i, j) / std::sqrt(g.cov(i, i) * g.cov(j, j)), 0.05);
  }
}

TEST(Samples, MarginalsAndCorrelationsMatchThePopulation) {
  const Gaussian g = body_like();
  expect_statistics(draw(g, 5000, 1), g);
}

TEST(Samples, AreReproducibleFromTheSeed) {
  const Gaussian g = body_like();
  EXPECT_EQ(draw(g, 10, 42), draw(g, 10, 42));
  EXPECT_NE(draw(g, 10, 42), draw(g, 10, 43));
}

TEST(Samples, RangesRedrawOutliers) {
  const Gaussian g = body_like();
  const Eigen::VectorXd lo = g.mean.array() - 2 * g.cov.diagonal().array().sqrt();
  const Eigen::VectorXd hi = g.mean.array() + 2 * g.cov.diagonal().array().sqrt();
  std::size_t rejected = 0;
  const Eigen::MatrixXd X = draw(g, 2000, 3, &lo, &hi, &rejected);
  EXPECT_GT(rejected, 100u);
  for (Eigen::Index r = 0; r < X.rows(); ++r) ASSERT_TRUE((X.row(r).transpose().array() >= lo.array()).all());
  const Eigen::VectorXd tight = g.mean.array() + 1e-9;
  EXPECT_THROW(draw(g, 10, 3, &tight, &tight), RangeError);
}

TEST(Samples, ConditionedDrawsKeepTheGivenItemsAndFollowTheRegression) {
  const Gaussian g = body_like();
  const Gaussian c = condition(g, {0}, Eigen::VectorXd::Constant(1, 1780.0));
  const Eigen::MatrixXd X = draw(c, 4000, 5);
  EXPECT_TRUE((X.col(0).array() == 1780.0).all() || (X.col(0).array() - 1780.0).abs().maxCoeff() < 1e-9);
  // Item 2's conditional mean: m2 + s20 / s00 (1780 - m0).
  EXPECT_NEAR(X.col(2).mean(), 420 + g.cov(2, 0) / g.cov(0, 0) * 130, 1.0);
  EXPECT_NEAR(c.cov(2, 2), g.cov(2, 2) * (1 - 0.8 * 0.8), 1e-9);
}

TEST(Samples, ReweightedMarginalsAreTheTargetsAndTheRestFollows) {
  const Gaussian g = body_like();
  const Gaussian w = with_marginals(g, {{0, 1600, 60}, {3, 80, 15}});
  EXPECT_NEAR(w.mean[0], 1600, 1e-9);
  EXPECT_NEAR(std::sqrt(w.cov(0, 0)), 60, 1e-9);
  EXPECT_NEAR(std::sqrt(w.cov(3, 3)), 15, 1e-9);
  EXPECT_NEAR(w.cov(0, 3) / (60 * 15), 0.5, 1e-12);  // the targets' correlation is kept
  // The others' conditional distribution given the targets is unchanged.
  const Eigen::Vector2d at(1700, 75);
  const Gaussian a = condition(g, {0, 3}, at), b = condition(w, {0, 3}, at);
  EXPECT_TRUE(a.mean.isApprox(b.mean, 1e-10));
  EXPECT_TRUE(a.cov.isApprox(b.cov, 1e-8));
  expect_statistics(draw(w, 5000, 9), w);
  EXPECT_THROW(with_marginals(g, {{0, 1600, -1}}), InvalidInputError);
}

}  // namespace
}  // namespace mnk::families
