#include "population/fit_report.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mnk::population {
namespace {

TEST(FitReport, StatisticsPerItemAndSplit) {
  PopulationFile f;
  f.header.items = {"stature", "weight"};
  // Train: stature errors 1..20 mm, weight errors -0.5 kg; test: stature error 10 mm.
  for (int k = 1; k <= 20; ++k) {
    PopulationRecord r;
    r.split = io::Split::Train;
    r.targets = {1700, 70};
    r.measured = {1700.0 + k, 69.5};
    f.records.push_back(r);
  }
  PopulationRecord t;
  t.split = io::Split::Test;
  t.targets = {1600, 60};
  t.measured = {1590, 61};
  f.records.push_back(t);
  const auto s = item_error_stats(f);
  ASSERT_EQ(s.size(), 6u);  // 2 items x (train, test, all)
  const auto& st = s[0];
  EXPECT_EQ(st.item, "stature");
  EXPECT_EQ(st.split, "train");
  EXPECT_EQ(st.n, 20u);
  EXPECT_DOUBLE_EQ(st.mean_abs, 10.5);
  EXPECT_DOUBLE_EQ(st.p95_abs, 19);  // nearest rank: the 19th of 20
  EXPECT_DOUBLE_EQ(st.max_abs, 20);
  EXPECT_DOUBLE_EQ(st.iso_limit, 4);
  EXPECT_DOUBLE_EQ(st.within_limit, 4.0 / 20.0);
  EXPECT_DOUBLE_EQ(s[1].bias, -0.5);
  EXPECT_TRUE(std::isnan(s[1].within_limit));  // weight has no ISO limit
  EXPECT_EQ(s[2].split, "test");
  EXPECT_DOUBLE_EQ(s[2].bias, -10);
  EXPECT_EQ(s[4].split, "all");
  EXPECT_EQ(s[4].n, 21u);
  const std::string csv = format_fit_report_csv(s);
  EXPECT_NE(csv.find("stature,mm,height,4,train,20,10.500,19.000,20.000,10.500,0.2000"), std::string::npos) << csv;
  const std::string md = format_fit_report_markdown(s, f);
  EXPECT_NE(md.find("| stature | mm | height | 4 | 10.50 | 19.00 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace mnk::population
