#include "eval/scenarios.h"

#include <algorithm>

#include "core/error.h"
#include "core/splitmix64.h"
#include "eval/subjects.h"
#include "measure/items.h"

namespace mnk::eval {
namespace {

std::vector<int> items_named(const std::vector<std::string>& ids) {
  const auto& items = measure::standard_items();
  std::vector<int> out;
  for (const auto& id : ids) {
    const auto it = std::find_if(items.begin(), items.end(), [&](const auto& d) { return d.id == id; });
    if (it == items.end()) throw NotFoundError("no standard item '" + id + "'");
    out.push_back(static_cast<int>(it - items.begin()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

char scenario_key(Scenario s) { return static_cast<char>('a' + static_cast<int>(s)); }

std::string scenario_description(Scenario s) {
  switch (s) {
    case Scenario::A: return "all 27 items with an ANSUR II value given (gender, age, 25 measured items)";
    case Scenario::B: return "gender, stature, weight";
    case Scenario::C: return "gender, age, stature, weight, chest, waist and hip circumference";
    case Scenario::D: return "gender + 5 items drawn per person (seeded) from the 26 of (a)";
  }
  return "";
}

Scenario scenario_from_key(char key) {
  if (key < 'a' || key > 'd')
    throw InvalidInputError(std::string("scenario '") + key + "' is not one of a, b, c, d");
  return static_cast<Scenario>(key - 'a');
}

std::vector<int> given_items(Scenario s, int64_t subject_id, uint64_t seed) {
  switch (s) {
    case Scenario::A: return known_items();
    case Scenario::B: return items_named({"stature", "weight"});
    case Scenario::C:
      return items_named({"age", "stature", "weight", "chest_circumference", "waist_circumference", "hip_circumference"});
    case Scenario::D: {
      // One stream per person, so a person's items do not depend on which others are evaluated.
      SplitMix64 rng(seed ^ (static_cast<uint64_t>(subject_id) * 0xD1B54A32D192ED03ull));
      std::vector<int> pool = known_items();
      for (int k = 0; k < kRandomItemCount; ++k) {  // partial Fisher-Yates
        const auto j = static_cast<std::size_t>(k) + rng.below(pool.size() - static_cast<std::size_t>(k));
        std::swap(pool[static_cast<std::size_t>(k)], pool[j]);
      }
      pool.resize(kRandomItemCount);
      std::sort(pool.begin(), pool.end());
      return pool;
    }
  }
  throw InvalidInputError("unknown scenario");
}

}  // namespace mnk::eval
