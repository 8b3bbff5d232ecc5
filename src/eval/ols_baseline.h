// Baseline 1: ordinary least squares from the given items to every other item, fitted on the
// train split per gender and per distinct given-item set (cached). A statistical predictor:
// it returns the given values unchanged for the requested items.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "eval/linear_fit.h"
#include "eval/method.h"
#include "eval/subjects.h"

namespace mnk::eval {

class OlsBaseline : public Method {
 public:
  // train: the training people (both genders); each gender needs more people than any given
  // set has items (InvalidInputError at the first predict otherwise).
  explicit OlsBaseline(std::vector<Subject> train);
  std::string name() const override { return "ols"; }
  std::string description() const override;
  Prediction predict(bool male, const std::vector<int>& given_items, const Eigen::VectorXd& given_values) override;

  // The map of one gender and sorted given set from the given values to body_items().
  const AffineMap& fit(bool male, const std::vector<int>& sorted_given);

 private:
  std::vector<Subject> train_;
  std::map<std::pair<bool, std::vector<int>>, AffineMap> cache_;
};

}  // namespace mnk::eval
