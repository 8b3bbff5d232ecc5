#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/splitmix64.h"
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

// The leave-one-out distances in closed form are those of refitting without each person: the
// radius at rank r is the r-th smallest of the refitted distances.
TEST(Boundary, CalibratedRadiusIsTheRankedLeaveOneOutDistance) {
  const Eigen::MatrixXd all = draw(body_like(), 30, 3);
  const Eigen::MatrixXd X = all.leftCols(3);
  std::vector<double> d2;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    Eigen::MatrixXd rest(X.rows() - 1, X.cols());
    for (Eigen::Index r = 0, j = 0; r < X.rows(); ++r)
      if (r != i) rest.row(j++) = X.row(r);
    const Eigen::VectorXd m = rest.colwise().mean().transpose();
    const Eigen::MatrixXd c = rest.rowwise() - m.transpose();
    const Gaussian g{m, c.transpose() * c / static_cast<double>(rest.rows() - 1)};
    d2.push_back(mahalanobis_squared(g, X.row(i).transpose()));
  }
  std::sort(d2.begin(), d2.end());
  EXPECT_NEAR(calibrated_radius(X, 0.90), std::sqrt(d2[27]), 1e-9);  // ceil(0.9 * 31) = 28
  EXPECT_NEAR(calibrated_radius(X, 0.50), std::sqrt(d2[15]), 1e-9);  // ceil(0.5 * 31) = 16
  EXPECT_NEAR(calibrated_radius(X, 30.0 / 31), std::sqrt(d2[29]), 1e-9);
  EXPECT_THROW(calibrated_radius(X, 0.97), InvalidInputError);       // ceil(0.97 * 31) = 31 > 30
  EXPECT_THROW(calibrated_radius(X.topRows(5), 0.5), InvalidInputError);  // n <= k + 2
}

// A multivariate t population (5 degrees of freedom: heavy tails, like body weight's): the
// chi-square ellipsoid of its mean and covariance holds fewer than 99% of new people, the
// calibrated one holds the level within 4 standard errors of its 20,000 calibration people.
TEST(Boundary, CalibratedRadiusHoldsTheLevelOfAHeavyTailedPopulation) {
  const Gaussian g = body_like();
  const int nu = 5;
  auto t_people = [&](std::size_t n, uint64_t seed) {
    Eigen::MatrixXd X = draw({Eigen::VectorXd::Zero(4), g.cov}, n, seed);
    const Eigen::MatrixXd w = draw({Eigen::VectorXd::Zero(nu), Eigen::MatrixXd::Identity(nu, nu)}, n, seed + 1);
    for (Eigen::Index r = 0; r < X.rows(); ++r)
      X.row(r) = g.mean.transpose() + X.row(r) / std::sqrt(w.row(r).squaredNorm() / nu);
    return X;
  };
  const Eigen::MatrixXd calibration = t_people(20000, 11), fresh = t_people(200000, 21);
  const std::vector<int> key = {0, 3};
  Eigen::MatrixXd fresh_key(fresh.rows(), 2);
  fresh_key << fresh.col(0), fresh.col(3);
  for (double level : {0.90, 0.95, 0.99}) {
    const BoundaryFamily calibrated = boundary_family_of_people(calibration, key, level, true);
    const BoundaryFamily gaussian = boundary_family(Gaussian{calibrated.key.mean, calibrated.key.cov}, {0, 1}, level, false);
    const double se = std::sqrt(level * (1 - level) / 20000.0);
    EXPECT_NEAR(coverage(calibrated, fresh_key), level, 4 * se) << level;
    if (level == 0.99) {
      EXPECT_LT(coverage(gaussian, fresh_key), level - 0.015);
    }
    for (const auto& p : calibrated.points)
      EXPECT_NEAR(std::sqrt(mahalanobis_squared(calibrated.key, p.values)), calibrated.radius, 1e-9) << p.name;
  }
}

// On a Gaussian population the calibrated radius is the chi-square one (within the calibration's
// own sampling error: 20,000 people put the 95% quantile's coverage within 0.15 points).
TEST(Boundary, CalibratedRadiusOfAGaussianPopulationIsTheChiSquareOne) {
  const Eigen::MatrixXd people = draw(body_like(), 20000, 5);
  const BoundaryFamily f = boundary_family_of_people(people, {0, 1, 2, 3}, 0.95, false);
  const double c2 = f.radius * f.radius;
  EXPECT_NEAR(chi_square_cdf(4, c2), 0.95, 4 * std::sqrt(0.95 * 0.05 / 20000.0));
  EXPECT_THROW(boundary_family_of_people(people, {0, 4}, 0.95, false), InvalidInputError);
  EXPECT_THROW(boundary_family_of_people(people, {1, 1}, 0.95, false), InvalidInputError);
  EXPECT_THROW(boundary_family_of_people(people.topRows(50), {0, 1}, 0.99, false), InvalidInputError);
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

TEST(Samples, APooledItemKeepsItsOwnMarginalAndTheMomentsOfTheGaussian) {
  const Gaussian g = body_like();
  // A skewed pool for item 3 with the Gaussian's mean and variance: 70 + 12 (e - 1), e ~ Exp(1).
  SplitMix64 rng(11);
  Eigen::VectorXd pool(20000);
  for (Eigen::Index i = 0; i < pool.size(); ++i) pool[i] = 70 + 12 * (-std::log(0.5 - rng.centered_unit()) - 1);
  pool = (pool.array() - pool.mean()) / std::sqrt((pool.array() - pool.mean()).square().mean()) * 12 + 70;
  const Eigen::MatrixXd X = draw_with_pool(g, 3, pool, 20000, 4);
  expect_statistics(X, g);
  for (Eigen::Index r = 0; r < 50; ++r) EXPECT_TRUE((pool.array() == X(r, 3)).any());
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
