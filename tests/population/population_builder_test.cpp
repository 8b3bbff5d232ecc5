// The build pipeline (subject choice, threads, records, resume, cancel) with a stand-in
// measurement function; the real tape is the measurement module's.
#include "population/population_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <filesystem>

#include <unistd.h>

#include "core/error.h"
#include "io/ansur_table.h"
#include "population/ansur_items.h"
#include "population/population_file.h"
#include "population/density.h"
#include "population/protocol_adjustment.h"
#include "population/tape_measure.h"
#include "population/standin_measure.h"
#include "support/shared_fixtures.h"
#include "support/test_data.h"

namespace mnk::population {
namespace {

struct TempFile {
  static int next() {
    static int n = 0;
    return n++;
  }
  std::string path = (std::filesystem::temp_directory_path() /
                      ("mnk_build_" + std::to_string(::getpid()) + "_" + std::to_string(next()) + ".mnkp"))
                         .string();
  ~TempFile() { std::filesystem::remove(path); }
};

TEST(PopulationBuilder, BuildsResumesAndStops) {
  TempFile f;
  BuildOptions o;
  o.shared_dir = test::shared_dir();
  o.output = f.path;
  o.split = SplitChoice::Test;
  o.limit = 3;
  o.threads = 2;
  o.fit.max_iterations = 2;
  std::size_t calls = 0;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 3u);
    return ++calls < 3;  // stop after the second record
  };
  BuildSummary s = build_population(o, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  EXPECT_TRUE(s.cancelled);
  EXPECT_EQ(s.fitted, 2u);
  EXPECT_THROW(read_population(f.path), CorruptError);  // unfinished
  EXPECT_EQ(read_population(f.path, true).records.size(), 2u);

  o.progress = nullptr;
  s = build_population(o, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  EXPECT_FALSE(s.cancelled);
  EXPECT_EQ(s.skipped, 2u);
  EXPECT_EQ(s.fitted, 1u);
  const PopulationFile p = read_population(f.path);
  ASSERT_TRUE(p.complete);
  ASSERT_EQ(p.records.size(), 3u);
  EXPECT_EQ(p.header.coefficients.size(), 4 + test::fitting_body_model().local_count());
  EXPECT_EQ(p.header.items.size(), ansur_items().size());

  // The records are the first three test subjects, and each record's numbers are its body's.
  const auto table = io::read_ansur(test::shared_dir() + "/data/ansur2");
  const auto split = io::read_split(test::shared_dir() + "/data/ansur2/split.csv");
  std::vector<int64_t> expected;
  for (const auto& sub : table.subjects)
    if (split.at(sub.id) == io::Split::Test && expected.size() < 3) expected.push_back(sub.id);
  std::vector<int64_t> got;
  for (const auto& r : p.records) {
    got.push_back(r.subject_id);
    EXPECT_EQ(r.split, io::Split::Test);
    const auto& sub = table.subject(r.subject_id);
    EXPECT_EQ(r.male, sub.male);
    EXPECT_EQ(r.ansur, sub.values);
    EXPECT_EQ(r.targets, ansur_item_values(table, sub));
    MatrixX3d V(static_cast<Eigen::Index>(r.vertices.size() / 3), 3);
    for (std::size_t i = 0; i < r.vertices.size(); ++i) V.data()[i] = r.vertices[i];
    const Eigen::VectorXd f2 = test::standin_measure(V);
    for (std::size_t i = 0; i < r.measured.size(); ++i) EXPECT_NEAR(f2[static_cast<Eigen::Index>(i)], r.measured[i], 1e-2);
  }
  std::sort(got.begin(), got.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(got, expected);
}

// The second stage on two test people with the real tape: the adjusted bodies measure nearer
// their people's protocol items than the fitted ones, the file says it is adjusted, and a file of
// the other kind is not resumed.
TEST(PopulationBuilder, TheProtocolAdjustmentBringsTheBodiesNearerTheirPeople) {
  TempFile plain, adjusted;
  const TapeMeasure female(test::shared_dir(), kDefaultDensityFemale), male(test::shared_dir(), kDefaultDensityMale);
  BuildOptions o;
  o.shared_dir = test::shared_dir();
  o.split = SplitChoice::Test;
  o.limit = 2;
  o.threads = 2;
  o.fit.max_iterations = 5;
  o.output = plain.path;
  ASSERT_EQ(build_population(o, test::fitting_body_model(), std::cref(female), std::cref(male)).fitted, 2u);
  const auto adjustment = std::make_shared<const ProtocolAdjustment>(test::shared_dir());
  o.adjustment = adjustment;
  EXPECT_THROW(build_population(o, test::fitting_body_model(), std::cref(female), std::cref(male)), InvalidInputError);  // not adjusted
  o.output = adjusted.path;
  const BuildSummary s = build_population(o, test::fitting_body_model(), std::cref(female), std::cref(male));
  ASSERT_EQ(s.fitted, 2u);
  EXPECT_EQ(s.adjustment_refused, 0u);
  const PopulationFile a = read_population(adjusted.path), p = read_population(plain.path);
  EXPECT_TRUE(a.header.protocol_adjusted());
  EXPECT_FALSE(p.header.protocol_adjusted());
  const auto table = io::read_ansur(test::shared_dir() + "/data/ansur2");
  const auto& measurer = adjustment->female_adjuster().measurer();
  std::vector<int> items;
  for (const auto& id : adjustment->item_ids()) items.push_back(measurer.find(id));
  for (std::size_t k = 0; k < 2; ++k) {
    // Records are in the order the workers finished.
    const std::size_t pk = a.records[k].subject_id == p.records[0].subject_id ? 0 : 1;
    ASSERT_EQ(a.records[k].subject_id, p.records[pk].subject_id);
    const auto targets = adjustment->targets(table, table.subject(a.records[k].subject_id));
    // The mean error in ISO limits over the protocol items, on each body (body frame, mm).
    auto error = [&](const PopulationRecord& r) {
      MatrixX3d V(static_cast<Eigen::Index>(r.vertices.size() / 3), 3);
      for (std::size_t i = 0; i < r.vertices.size(); ++i) V.data()[i] = r.vertices[i];
      const MatrixX3d B = adjustment->to_body_frame(V);
      const auto values = (r.male ? adjustment->male_adjuster() : adjustment->female_adjuster()).measurer().measure(B, items);
      double sum = 0;
      for (std::size_t i = 0; i < items.size(); ++i) {
        const double iso = measurer.items()[static_cast<std::size_t>(items[i])].iso_limit;
        sum += std::abs(values[i].value - targets[i]) / (iso > 0 ? iso : 1.0);
      }
      return sum / static_cast<double>(items.size());
    };
    const double before = error(p.records[pk]), after = error(a.records[k]);
    std::printf("subject %lld: mean error %.2f ISO limits fitted, %.2f adjusted\n",
                static_cast<long long>(a.records[k].subject_id), before, after);
    EXPECT_LT(after, 0.6 * before);
    // The record's standard-tape values are those of the adjusted body.
    MatrixX3d V(static_cast<Eigen::Index>(a.records[k].vertices.size() / 3), 3);
    for (std::size_t i = 0; i < a.records[k].vertices.size(); ++i) V.data()[i] = a.records[k].vertices[i];
    const Eigen::VectorXd m = (a.records[k].male ? male : female)(V);
    for (std::size_t i = 0; i < a.records[k].measured.size(); ++i)
      EXPECT_NEAR(m[static_cast<Eigen::Index>(i)], a.records[k].measured[i], 1e-2);
  }
}

// The workers of an adjusted build share one ProtocolAdjustment (its adjust() runs on several
// threads at once): two people on two threads give, record for record and to the last bit, what
// one thread gives. A short adjustment (2 steps in a small basis) keeps this light enough for
// ThreadSanitizer, which runs it in place of the test above (scripts/test-sanitizers.sh).
TEST(PopulationBuilder, AnAdjustedBuildOnTwoThreadsEqualsOneOnOneThread) {
  const TapeMeasure female(test::shared_dir(), kDefaultDensityFemale), male(test::shared_dir(), kDefaultDensityMale);
  ProtocolAdjustmentOptions ao;
  ao.max_iterations = 2;
  ao.basis.eigenfunctions = 60;
  ao.check_intersections = false;  // a tenth of the time; the check's own tests are tests/adjust's
  const auto adjustment = std::make_shared<const ProtocolAdjustment>(test::shared_dir(), ao);
  TempFile one, two;
  BuildOptions o;
  o.shared_dir = test::shared_dir();
  o.split = SplitChoice::Test;
  o.limit = 2;
  o.fit.max_iterations = 3;
  o.adjustment = adjustment;
  o.resume = false;
  o.threads = 1;
  o.output = one.path;
  ASSERT_EQ(build_population(o, test::fitting_body_model(), std::cref(female), std::cref(male)).fitted, 2u);
  o.threads = 2;
  o.output = two.path;
  ASSERT_EQ(build_population(o, test::fitting_body_model(), std::cref(female), std::cref(male)).fitted, 2u);
  auto by_subject = [](PopulationFile f) {
    std::sort(f.records.begin(), f.records.end(),
              [](const PopulationRecord& a, const PopulationRecord& b) { return a.subject_id < b.subject_id; });
    return f.records;
  };
  const auto a = by_subject(read_population(one.path)), b = by_subject(read_population(two.path));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].subject_id, b[k].subject_id);
    EXPECT_EQ(a[k].vertices, b[k].vertices) << "subject " << a[k].subject_id;
    EXPECT_EQ(a[k].measured, b[k].measured) << "subject " << a[k].subject_id;
  }
}

TEST(PopulationBuilder, AnUnfittableSubjectIsLeftOutAndListedAndTheBuildGoesOn) {
  TempFile f;
  BuildOptions o;
  o.shared_dir = test::shared_dir();
  o.output = f.path;
  o.limit = 3;
  o.threads = 1;
  std::set<int64_t> ids;
  {
    BuildOptions first = o;  // the same three subjects, fitted normally: their ids
    TempFile g;
    first.output = g.path;
    build_population(first, test::fitting_body_model(), test::standin_measure, test::standin_measure);
    for (const auto& r : read_population(g.path).records) ids.insert(r.subject_id);
  }
  ASSERT_EQ(ids.size(), 3u);
  auto failing = [](const MatrixX3d&) -> Eigen::VectorXd { throw SolverError("the tape lost its way"); };
  const BuildSummary s = build_population(o, test::fitting_body_model(), failing, failing);
  ASSERT_EQ(s.failures.size(), 3u);  // every subject failed, each listed with its reason
  EXPECT_EQ(s.fitted, 0u);
  for (const auto& fail : s.failures) {
    EXPECT_TRUE(ids.count(fail.subject_id)) << fail.subject_id;
    EXPECT_NE(fail.message.find("the tape lost its way"), std::string::npos) << fail.message;
  }
  EXPECT_TRUE(std::is_sorted(s.failures.begin(), s.failures.end(),
                             [](const FitFailure& a, const FitFailure& b) { return a.subject_id < b.subject_id; }));
  const PopulationFile file = read_population(f.path);
  EXPECT_TRUE(file.complete);  // finished: nothing left to resume but the failures
  EXPECT_TRUE(file.records.empty());
  o.shared_dir = "/nonexistent";
  EXPECT_THROW(build_population(o, test::fitting_body_model(), test::standin_measure, test::standin_measure), IoError);
}

}  // namespace
}  // namespace mnk::population
