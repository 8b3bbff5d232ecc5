// The evaluation's scenarios: which items a caller gives for a test person.
//   a: every item with an ANSUR II value (age and the 25 measured items; gender is always given)
//   b: stature and weight
//   c: age, stature, weight, chest, waist and hip circumference
//   d: 5 items drawn per person from the 26 of (a), deterministic in (seed, subject id)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mnk::eval {

enum class Scenario { A = 0, B = 1, C = 2, D = 3 };
inline constexpr int kScenarioCount = 4;
inline constexpr int kRandomItemCount = 5;

char scenario_key(Scenario s);              // 'a'..'d'
std::string scenario_description(Scenario s);
// InvalidInputError for anything but a..d.
Scenario scenario_from_key(char key);

// The given standard item indices for one person, sorted ascending.
std::vector<int> given_items(Scenario s, int64_t subject_id, uint64_t seed);

}  // namespace mnk::eval
