// The OLS baseline against a direct least-squares solve on synthetic people, and ridge with
// lambda 0 against OLS.
#include <gtest/gtest.h>

#include "core/error.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "eval/linear_fit.h"
#include "eval/ols_baseline.h"
#include "core/splitmix64.h"
#include "eval/item_index.h"
#include "measure/items.h"

namespace mnk::eval {
namespace {

double uniform(SplitMix64& r) { return static_cast<double>(r.next() >> 11) * 0x1.0p-53; }

// Synthetic people whose items depend linearly on stature and weight plus noise.
std::vector<Subject> synthetic_people(std::size_t n) {
  SplitMix64 rng(7);
  std::vector<Subject> out;
  const Eigen::Index m = static_cast<Eigen::Index>(measure::standard_items().size());
  for (std::size_t i = 0; i < n; ++i) {
    Subject s;
    s.id = static_cast<int64_t>(i + 1);
    s.male = i % 3 != 0;
    s.truth = Eigen::VectorXd::Constant(m, std::nan(""));
    const double stature = 1500 + 400 * uniform(rng), weight = 50 + 50 * uniform(rng);
    for (int k : known_items()) s.truth[k] = 0.1 * k * stature + (s.male ? 3.0 : -2.0) * weight + 20 * uniform(rng);
    s.truth[age_item()] = 18 + 40 * uniform(rng);
    out.push_back(s);
  }
  return out;
}

TEST(OlsBaseline, EqualsTheNormalEquationsSolution) {
  const auto people = synthetic_people(300);
  OlsBaseline ols(people);
  std::vector<int> given = {test::standard_item_index("stature"), test::standard_item_index("weight"), age_item()};
  std::sort(given.begin(), given.end());
  const auto& out = body_items();
  for (const bool male : {false, true}) {
    // Direct solve of (A^T A) beta = A^T y with A = [1 given].
    std::vector<const Subject*> rows;
    for (const auto& s : people)
      if (s.male == male) rows.push_back(&s);
    Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 4);
    Eigen::MatrixXd Y(A.rows(), static_cast<Eigen::Index>(out.size()));
    for (Eigen::Index r = 0; r < A.rows(); ++r) {
      A(r, 0) = 1;
      for (int c = 0; c < 3; ++c) A(r, c + 1) = rows[static_cast<std::size_t>(r)]->truth[given[static_cast<std::size_t>(c)]];
      for (Eigen::Index c = 0; c < Y.cols(); ++c) Y(r, c) = rows[static_cast<std::size_t>(r)]->truth[out[static_cast<std::size_t>(c)]];
    }
    const Eigen::MatrixXd beta = (A.transpose() * A).ldlt().solve(A.transpose() * Y);

    Eigen::VectorXd given_values(3);
    for (int c = 0; c < 3; ++c) {
      const int k = given[static_cast<std::size_t>(c)];
      given_values[c] = k == age_item() ? 30.0 : k == test::standard_item_index("stature") ? 1650.0 : 75.0;
    }
    // Reverse the call order: the baseline sorts the items itself.
    const std::vector<int> reversed(given.rbegin(), given.rend());
    const Eigen::VectorXd reversed_values = given_values.reverse();
    const auto p = ols.predict(male, reversed, reversed_values);
    Eigen::VectorXd a(4);
    a << 1, given_values;
    const Eigen::VectorXd expected = beta.transpose() * a;
    for (std::size_t c = 0; c < out.size(); ++c) {
      const int k = out[c];
      if (std::binary_search(given.begin(), given.end(), k)) {
        EXPECT_EQ(p.values[k], given_values[std::lower_bound(given.begin(), given.end(), k) - given.begin()]);
      } else {
        EXPECT_NEAR(p.values[k], expected[static_cast<Eigen::Index>(c)], 1e-7 * std::abs(expected[static_cast<Eigen::Index>(c)]))
            << measure::standard_items()[static_cast<std::size_t>(k)].id;
      }
    }
    EXPECT_TRUE(std::isnan(p.values[test::standard_item_index("armscye_circumference")]));
  }
}

TEST(LinearFit, RidgeWithoutPenaltyIsOlsAndDropsConstantColumns) {
  SplitMix64 rng(3);
  Eigen::MatrixXd X(50, 3), Y(50, 2);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = uniform(rng) * 10;
  for (Eigen::Index i = 0; i < Y.size(); ++i) Y.data()[i] = uniform(rng);
  const auto a = fit_ols(X, Y), b = fit_ridge(X, Y, 0.0);
  EXPECT_LT((a.B - b.B).norm(), 1e-9);
  EXPECT_LT((a.intercept - b.intercept).norm(), 1e-9);
  X.col(1).setConstant(4.0);
  const auto c = fit_ridge(X, Y, 0.5);
  EXPECT_EQ(c.B.row(1).norm(), 0.0);
  EXPECT_TRUE(c.apply(X.row(0).transpose()).allFinite());
  EXPECT_THROW(fit_ols(X.topRows(3), Y.topRows(3)), InvalidInputError);
  EXPECT_THROW(fit_ridge(X, Y, -1), InvalidInputError);
}

TEST(OlsBaseline, RejectsBadGivenItems) {
  OlsBaseline ols(synthetic_people(40));
  const Eigen::VectorXd two = Eigen::Vector2d(1700, 1700);
  EXPECT_THROW(ols.predict(true, {test::standard_item_index("stature"), test::standard_item_index("stature")}, two), InvalidInputError);
  EXPECT_THROW(ols.predict(true, {test::standard_item_index("gender"), test::standard_item_index("stature")}, two), InvalidInputError);
  EXPECT_THROW(ols.predict(true, {test::standard_item_index("armscye_circumference"), test::standard_item_index("stature")}, two), InvalidInputError);
  EXPECT_THROW(ols.predict(true, {test::standard_item_index("stature")}, two), InvalidInputError);
  EXPECT_THROW(ols.predict(true, {test::standard_item_index("stature"), test::standard_item_index("weight")}, Eigen::Vector2d(1700, std::nan(""))), InvalidInputError);
}

}  // namespace
}  // namespace mnk::eval
