#include "eval/ols_baseline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "measure/items.h"

namespace mnk::eval {

OlsBaseline::OlsBaseline(std::vector<Subject> train) : train_(std::move(train)) {}

std::string OlsBaseline::description() const {
  return "ordinary least squares (intercept + given items) to each other item, per gender and given-item set, on " +
         std::to_string(train_.size()) + " train people";
}

const AffineMap& OlsBaseline::fit(bool male, const std::vector<int>& sorted_given) {
  const auto key = std::make_pair(male, sorted_given);
  if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
  const auto& out = body_items();
  std::vector<const Subject*> rows;
  for (const auto& s : train_)
    if (s.male == male) rows.push_back(&s);
  Eigen::MatrixXd X(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(sorted_given.size()));
  Eigen::MatrixXd Y(X.rows(), static_cast<Eigen::Index>(out.size()));
  for (Eigen::Index r = 0; r < X.rows(); ++r) {
    const auto& t = rows[static_cast<std::size_t>(r)]->truth;
    for (Eigen::Index c = 0; c < X.cols(); ++c) X(r, c) = t[sorted_given[static_cast<std::size_t>(c)]];
    for (Eigen::Index c = 0; c < Y.cols(); ++c) Y(r, c) = t[out[static_cast<std::size_t>(c)]];
  }
  return cache_.emplace(key, fit_ols(X, Y)).first->second;
}

Prediction OlsBaseline::predict(bool male, const std::vector<int>& given_items, const Eigen::VectorXd& given_values) {
  const auto order = check_given(given_items, given_values);
  std::vector<int> sorted(order.size());
  Eigen::VectorXd x(static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted[k] = given_items[order[k]];
    x[static_cast<Eigen::Index>(k)] = given_values[static_cast<Eigen::Index>(order[k])];
  }
  const AffineMap& map = fit(male, sorted);  // training, outside the timed part
  const auto t0 = std::chrono::steady_clock::now();
  Prediction p;
  p.values = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(measure::standard_items().size()),
                                       std::numeric_limits<double>::quiet_NaN());
  const Eigen::VectorXd y = map.apply(x);
  const auto& out = body_items();
  for (std::size_t c = 0; c < out.size(); ++c) p.values[out[c]] = y[static_cast<Eigen::Index>(c)];
  for (std::size_t k = 0; k < sorted.size(); ++k) p.values[sorted[k]] = x[static_cast<Eigen::Index>(k)];
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace mnk::eval
