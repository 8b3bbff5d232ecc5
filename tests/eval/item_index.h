// The index of a thesis item id in measure::standard_items(), or -1: how the evaluation's tests
// name the columns they check.
#pragma once

#include <cstddef>

#include "measure/items.h"

namespace mnk::test {

inline int standard_item_index(const char* id) {
  const auto& items = measure::standard_items();
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].id == id) return static_cast<int>(k);
  return -1;
}

}  // namespace mnk::test
