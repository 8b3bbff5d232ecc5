#include <gtest/gtest.h>

#include "core/error.h"

#include <algorithm>
#include <map>

#include "eval/scenarios.h"
#include "eval/subjects.h"
#include "measure/items.h"

namespace mnk::eval {
namespace {

TEST(Scenarios, FixedScenariosGiveTheirItems) {
  EXPECT_EQ(given_items(Scenario::A, 1, 1), known_items());
  EXPECT_EQ(known_items().size(), 26u);  // 27 with gender
  EXPECT_EQ(given_items(Scenario::B, 1, 1).size(), 2u);
  const auto c = given_items(Scenario::C, 1, 1);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_TRUE(std::binary_search(c.begin(), c.end(), age_item()));
}

TEST(Scenarios, RandomItemsAreDeterministicPerSeedAndPerson) {
  const auto& known = known_items();
  std::map<int, int> hits;
  int differ = 0;
  for (int64_t id = 10000; id < 12000; ++id) {
    const auto g = given_items(Scenario::D, id, 42);
    EXPECT_EQ(g, given_items(Scenario::D, id, 42));
    ASSERT_EQ(g.size(), 5u);
    EXPECT_TRUE(std::is_sorted(g.begin(), g.end()));
    EXPECT_TRUE(std::adjacent_find(g.begin(), g.end()) == g.end()) << "an item drawn twice";
    for (int i : g) {
      EXPECT_TRUE(std::binary_search(known.begin(), known.end(), i));
      ++hits[i];
    }
    differ += g != given_items(Scenario::D, id, 43);
  }
  EXPECT_GT(differ, 1900);
  // 2000 x 5 draws over 26 items: ~385 each; a biased draw would leave some far off.
  ASSERT_EQ(hits.size(), known.size());
  for (const auto& [i, n] : hits) EXPECT_NEAR(n, 10000.0 / 26.0, 80.0) << measure::standard_items()[static_cast<std::size_t>(i)].id;
  // Pinned draw (recorded from this implementation): the generator and the mapping are our own,
  // so it holds on every platform and standard library; a change of the draw changes it.
  const auto pinned = given_items(Scenario::D, 10027, 1);
  std::vector<std::string> ids;
  for (int i : pinned) ids.push_back(measure::standard_items()[static_cast<std::size_t>(i)].id);
  EXPECT_EQ(ids, (std::vector<std::string>{"arm_length_shoulder_elbow", "chest_circumference", "face_length",
                                           "hip_circumference", "neck_base_circumference"}));
}

TEST(Scenarios, KeysRoundTrip) {
  for (char k : {'a', 'b', 'c', 'd'}) EXPECT_EQ(scenario_key(scenario_from_key(k)), k);
  EXPECT_THROW(scenario_from_key('e'), InvalidInputError);
}

}  // namespace
}  // namespace mnk::eval
