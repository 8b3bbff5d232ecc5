#include "makehuman/macro_weights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace mnk::makehuman {
namespace {

std::map<std::string, double> as_map(const std::vector<WeightedTarget>& v) {
  std::map<std::string, double> m;
  for (const auto& t : v) {
    EXPECT_EQ(m.count(t.name), 0u) << t.name;
    m[t.name] = t.weight;
  }
  return m;
}

TEST(MacroWeights, AgeMapFollowsTheAnchors) {
  EXPECT_DOUBLE_EQ(age_slider_from_years(1), 0.0);
  EXPECT_DOUBLE_EQ(age_slider_from_years(11), 0.1875);
  EXPECT_DOUBLE_EQ(age_slider_from_years(25), 0.5);
  EXPECT_DOUBLE_EQ(age_slider_from_years(90), 1.0);
  EXPECT_NEAR(age_slider_from_years(57.5), 0.75, 1e-12);
  EXPECT_NEAR(age_years_from_slider(age_slider_from_years(37.0)), 37.0, 1e-12);
  EXPECT_THROW(age_slider_from_years(0.5), RangeError);
  EXPECT_THROW(age_slider_from_years(91), RangeError);
}

TEST(MacroWeights, YoungAverageCaucasianMaleIsTwoTargets) {
  MacroParams m;
  m.gender = 1;
  m.african = m.asian = 0;
  m.caucasian = 1;
  const auto w = as_map(macro_targets(m));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_DOUBLE_EQ(w.at("macrodetails/caucasian-male-young"), 1.0);
  EXPECT_DOUBLE_EQ(w.at("macrodetails/universal-male-young-averagemuscle-averageweight"), 1.0);
}

TEST(MacroWeights, ProductsOfHatWeights) {
  MacroParams m;
  m.gender = 0.25;
  m.age = age_slider_from_years(35);  // between young (25) and old (90)
  m.muscle = 0.8;                     // average 0.4, max 0.6
  m.weight = 0.1;                     // min 0.8, average 0.2
  m.height = 0.9;                     // maxheight, 0.8
  m.proportions = 0.25;               // uncommon, 0.5
  m.african = 0.2;
  m.asian = 0.3;
  m.caucasian = 0.5;
  const double old_w = (35.0 - 25.0) / 65.0;
  const auto w = as_map(macro_targets(m));
  EXPECT_NEAR(w.at("macrodetails/asian-male-old"), 0.3 * 0.25 * old_w, 1e-12);
  EXPECT_NEAR(w.at("macrodetails/african-female-young"), 0.2 * 0.75 * (1 - old_w), 1e-12);
  EXPECT_NEAR(w.at("macrodetails/universal-female-old-maxmuscle-minweight"), 0.75 * old_w * 0.6 * 0.8, 1e-12);
  EXPECT_NEAR(w.at("macrodetails/height/male-young-averagemuscle-averageweight-maxheight"),
              0.25 * (1 - old_w) * 0.4 * 0.2 * 0.8, 1e-12);
  EXPECT_NEAR(w.at("macrodetails/proportions/male-old-maxmuscle-averageweight-uncommonproportions"),
              0.25 * old_w * 0.6 * 0.2 * 0.5, 1e-12);
  EXPECT_EQ(w.count("macrodetails/height/male-young-averagemuscle-averageweight-minheight"), 0u);
  // The universal weights of one gender x age split 1 over muscle x weight.
  double sum = 0;
  for (const auto& [name, v] : w)
    if (name.rfind("macrodetails/universal-", 0) == 0) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // Every name it returns is one a library loads for these ages.
  const auto all = all_macro_target_names(17);
  for (const auto& [name, v] : w) EXPECT_NE(std::find(all.begin(), all.end(), name), all.end()) << name;
}

TEST(MacroWeights, NeutralSlidersAddNoHeightOrProportionTargets) {
  for (const auto& t : macro_targets(MacroParams{})) {
    EXPECT_EQ(t.name.find("height/"), std::string::npos) << t.name;
    EXPECT_EQ(t.name.find("proportions/"), std::string::npos) << t.name;
  }
}

TEST(MacroWeights, OutOfRangeIsARangeError) {
  MacroParams m;
  m.weight = 1.2;
  EXPECT_THROW(macro_targets(m), RangeError);
  m = {};
  m.asian = 0.5;  // sum 1.1667
  EXPECT_THROW(macro_targets(m), RangeError);
  m = {};
  m.height = std::nan("");
  EXPECT_THROW(check_macro(m), RangeError);
}

TEST(MacroWeights, AllNamesCountMatchesTheData) {
  // 2 genders x 4 ages x (3 races + 9 universal + 18 height) + 2 x 3 ages x 18 proportions,
  // i.e. the 24 + 72 + 144 + 108 files of targets/macrodetails.
  EXPECT_EQ(all_macro_target_names(1).size(), 24u + 72u + 144u + 108u);
  EXPECT_EQ(all_macro_target_names(17).size(), 18u + 54u + 108u + 108u);
}

}  // namespace
}  // namespace mnk::makehuman
