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
#include "support/test_data.h"

namespace mnk::population {
namespace {

const makehuman::BodyModel& model() {
  static const makehuman::BodyModel m(test::shared_dir() + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  return m;
}

// Each item is a different smooth functional of the body, in mm-like magnitudes.
Eigen::VectorXd standin(const MatrixX3d& V) {
  const auto m = static_cast<Eigen::Index>(ansur_items().size());
  Eigen::VectorXd f(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index a = (i * 997) % V.rows(), b = (i * 7919 + 13) % V.rows();
    f[i] = 1000.0 * (V.row(a) - V.row(b)).norm() + 100.0 * V(a, 1);
  }
  return f;
}

struct TempFile {
  std::string path = (std::filesystem::temp_directory_path() / ("mnk_build_" + std::to_string(::getpid()) + ".mnkp")).string();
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
  BuildSummary s = build_population(o, model(), standin, standin);
  EXPECT_TRUE(s.cancelled);
  EXPECT_EQ(s.fitted, 2u);
  EXPECT_THROW(read_population(f.path), CorruptError);  // unfinished
  EXPECT_EQ(read_population(f.path, true).records.size(), 2u);

  o.progress = nullptr;
  s = build_population(o, model(), standin, standin);
  EXPECT_FALSE(s.cancelled);
  EXPECT_EQ(s.skipped, 2u);
  EXPECT_EQ(s.fitted, 1u);
  const PopulationFile p = read_population(f.path);
  ASSERT_TRUE(p.complete);
  ASSERT_EQ(p.records.size(), 3u);
  EXPECT_EQ(p.header.coefficients.size(), 4 + model().local_count());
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
    const Eigen::VectorXd f2 = standin(V);
    for (std::size_t i = 0; i < r.measured.size(); ++i) EXPECT_NEAR(f2[static_cast<Eigen::Index>(i)], r.measured[i], 1e-2);
  }
  std::sort(got.begin(), got.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(got, expected);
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
    build_population(first, model(), standin, standin);
    for (const auto& r : read_population(g.path).records) ids.insert(r.subject_id);
  }
  ASSERT_EQ(ids.size(), 3u);
  auto failing = [](const MatrixX3d&) -> Eigen::VectorXd { throw SolverError("the tape lost its way"); };
  const BuildSummary s = build_population(o, model(), failing, failing);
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
  EXPECT_THROW(build_population(o, model(), standin, standin), IoError);
}

}  // namespace
}  // namespace mnk::population
