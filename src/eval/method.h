// The interface every evaluated method implements: given a gender and some items, produce a
// body (or a direct prediction) and report the value of every item.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mnk::eval {

struct Prediction {
  // One value per item of measure::standard_items(), in the item's unit: what the produced
  // body measures (mesh methods measure it with the tape) or what a statistical predictor
  // predicts. NaN where the method has no value (the harness counts that as a failure).
  Eigen::VectorXd values;
  // Wall time to produce the body, in seconds, without one-time training work (e.g. a
  // regression fitted once per distinct given-item set and cached) and without measuring it.
  double seconds = 0;
};

class Method {
 public:
  virtual ~Method() = default;
  virtual std::string name() const = 0;
  // One line for the summary: what the method is and how it was trained.
  virtual std::string description() const = 0;
  // given_items: distinct indices into measure::standard_items() (never gender: it is `male`);
  // given_values: their values, same order. Called from one thread at a time.
  virtual Prediction predict(bool male, const std::vector<int>& given_items, const Eigen::VectorXd& given_values) = 0;
};

// Checks a predict() call's arguments: sizes agree, indices are known items (not gender),
// distinct, values finite. InvalidInputError naming the item otherwise. Returns the
// permutation that sorts given_items.
std::vector<std::size_t> check_given(const std::vector<int>& given_items, const Eigen::VectorXd& given_values);

}  // namespace mnk::eval
