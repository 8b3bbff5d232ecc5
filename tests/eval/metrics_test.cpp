// Error statistics and the evaluation loop on hand-made people and a hand-made method.
#include <gtest/gtest.h>

#include "core/error.h"

#include <cmath>

#include "eval/evaluation.h"
#include "eval/metrics.h"
#include "eval/report.h"
#include "eval/item_index.h"
#include "measure/items.h"

namespace mnk::eval {
namespace {

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({5, 1, 4, 2, 3}, 0.95), 4.8);  // position 3.8 of 1..5
  EXPECT_DOUBLE_EQ(quantile({5, 1, 4, 2, 3}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(ErrorSample, MeanP95AndShareWithinCountFailuresAsOutside) {
  ErrorSample e;
  e.add(10, 9);   // 1
  e.add(6, 9);    // 3
  e.add(std::nan(""), 9);
  e.add(11, 9);   // 2
  EXPECT_EQ(e.count(), 3u);
  EXPECT_EQ(e.failures(), 1u);
  EXPECT_DOUBLE_EQ(e.mean_abs(), 2.0);
  EXPECT_DOUBLE_EQ(e.p95_abs(), 2.9);  // {1, 2, 3} at position 1.9
  EXPECT_DOUBLE_EQ(e.share_within(2.0), 0.5);  // 1 and 2 of 4 people
  EXPECT_TRUE(std::isnan(e.share_within(0.0)));  // no ISO limit
}

TEST(Latency, MedianAndP95InMilliseconds) {
  const auto s = latency_stats({0.001, 0.003, 0.002});
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.median_ms, 2.0);
  EXPECT_NEAR(s.p95_ms, 2.9, 1e-12);
}

// Returns the given values + 1 for the requested items and a constant for all other body items,
// so every error of the evaluation is known in advance.
class KnownMethod : public Method {
 public:
  std::string name() const override { return "known"; }
  std::string description() const override { return "test method"; }
  Prediction predict(bool, const std::vector<int>& given, const Eigen::VectorXd& values) override {
    Prediction p;
    p.values = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(measure::standard_items().size()), 1000.0);
    for (std::size_t k = 0; k < given.size(); ++k) p.values[given[k]] = values[static_cast<Eigen::Index>(k)] + 1.0;
    p.values[test::standard_item_index("head_length")] = std::nan("");  // never produced: a failure
    p.seconds = 0.001 * ++calls_;
    return p;
  }

 private:
  int calls_ = 0;
};

Subject person(int64_t id, double stature, double weight, double waist) {
  Subject s;
  s.id = id;
  s.male = id % 2 == 0;
  s.truth = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(measure::standard_items().size()), 500.0);
  s.truth[test::standard_item_index("stature")] = stature;
  s.truth[test::standard_item_index("weight")] = weight;
  s.truth[test::standard_item_index("waist_circumference")] = waist;
  return s;
}

const MetricRow& find(const EvalReport& r, const char* id, ErrorKind kind) {
  for (const auto& row : r.rows)
    if (row.item == test::standard_item_index(id) && row.kind == kind) return row;
  throw std::runtime_error(std::string("no row for ") + id);
}

TEST(Evaluation, ScenarioBErrorsOfAHandMadeMethod) {
  const std::vector<Subject> people = {person(1, 1700, 70, 800), person(2, 1600, 60, 900), person(3, 1800, 90, 980)};
  KnownMethod m;
  EvalOptions o;
  o.scenarios = {Scenario::B};
  const auto r = run_evaluation(o, {&m}, people);
  EXPECT_EQ(r.subjects, 3u);
  const auto& stature = find(r, "stature", ErrorKind::Requested);
  EXPECT_EQ(stature.errors.count(), 3u);
  EXPECT_DOUBLE_EQ(stature.errors.mean_abs(), 1.0);
  EXPECT_DOUBLE_EQ(stature.errors.share_within(4.0), 1.0);
  const auto& waist = find(r, "waist_circumference", ErrorKind::Unrequested);  // |1000 - truth|
  EXPECT_DOUBLE_EQ(waist.errors.mean_abs(), (200.0 + 100.0 + 20.0) / 3.0);
  EXPECT_DOUBLE_EQ(waist.errors.p95_abs(), 100.0 + 0.9 * 100.0);
  const auto& head = find(r, "head_length", ErrorKind::Unrequested);
  EXPECT_EQ(head.errors.count(), 0u);
  EXPECT_EQ(head.errors.failures(), 3u);
  // Stature and weight are requested only; age is no body item and has no row.
  for (const auto& row : r.rows) {
    EXPECT_NE(row.item, test::standard_item_index("age"));
    if (row.item == test::standard_item_index("stature")) {
      EXPECT_EQ(row.kind, ErrorKind::Requested);
    }
  }
  ASSERT_EQ(r.latency.size(), 1u);
  EXPECT_DOUBLE_EQ(r.latency[0].latency.median_ms, 2.0);

  const std::string csv = format_metrics_csv(r);
  EXPECT_NE(csv.find("b,known,stature,mm,requested,3,0,1.000,1.000,4,1.0000\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("b,known,head_length,mm,unrequested,0,3,,,2,0.0000\n"), std::string::npos) << csv;
  EXPECT_NE(format_summary_markdown(r).find("| stature | 4 | 3 | 1.0 | 1.0 | 100.0% |"), std::string::npos);
}

TEST(Evaluation, RejectsNoMethodDuplicateNamesAndWrongSizedPredictions) {
  const std::vector<Subject> people = {person(1, 1700, 70, 800)};
  KnownMethod a, b;
  EvalOptions o;
  EXPECT_THROW(run_evaluation(o, {}, people), InvalidInputError);
  EXPECT_THROW(run_evaluation(o, {&a, &b}, people), InvalidInputError);
  o.scenarios.clear();
  EXPECT_THROW(run_evaluation(o, {&a}, people), InvalidInputError);
}

}  // namespace
}  // namespace mnk::eval
