#include "eval/method.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "eval/subjects.h"
#include "measure/items.h"

namespace mnk::eval {

std::vector<std::size_t> check_given(const std::vector<int>& given_items, const Eigen::VectorXd& given_values) {
  if (static_cast<Eigen::Index>(given_items.size()) != given_values.size())
    throw InvalidInputError(std::to_string(given_items.size()) + " given items but " +
                            std::to_string(given_values.size()) + " values");
  const auto& items = measure::standard_items();
  const auto& known = known_items();
  for (std::size_t k = 0; k < given_items.size(); ++k) {
    const int i = given_items[k];
    if (std::find(known.begin(), known.end(), i) == known.end())
      throw InvalidInputError("item index " + std::to_string(i) + " is not an item with an ANSUR II value");
    if (!std::isfinite(given_values[static_cast<Eigen::Index>(k)]))
      throw InvalidInputError("item '" + items[static_cast<std::size_t>(i)].id + "' has a non-finite value");
  }
  std::vector<std::size_t> order(given_items.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return given_items[a] < given_items[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (given_items[order[k]] == given_items[order[k - 1]])
      throw InvalidInputError("item '" + items[static_cast<std::size_t>(given_items[order[k]])].id + "' is given twice");
  return order;
}

}  // namespace mnk::eval
