// The CI-sized evaluation: 50 ANSUR II test people, all four scenarios, both baselines. The
// PCA baseline's train bodies are 30 train subjects (15 women, 15 men) fitted once by the
// fixture with the population module's fitter (a real population file is too large for CI).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "body/template.h"
#include "eval/baselines.h"
#include "eval/evaluation.h"
#include "eval/ols_baseline.h"
#include "eval/pca_baseline.h"
#include "eval/report.h"
#include "fit/body_fitter.h"
#include "io/ansur_table.h"
#include "makehuman/body_model.h"
#include "measure/items.h"
#include "population/ansur_items.h"
#include "population/density.h"
#include "population/population_builder.h"
#include "population/tape_measure.h"
#include "support/test_data.h"

namespace mnk::eval {
namespace {

struct Fixture {
  io::AnsurTable table;
  std::unordered_map<int64_t, io::Split> split;
  std::shared_ptr<const measure::Tape> tape[2];  // [male]
  std::vector<TrainingBody> bodies;
  std::vector<Subject> train;
  double fit_seconds = 0;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const std::string shared = test::shared_dir();
    x.table = io::read_ansur(shared + "/data/ansur2");
    x.split = io::read_split(shared + "/data/ansur2/split.csv");
    x.train = split_subjects(x.table, x.split, io::Split::Train);
    const auto tmpl = body::load_template(shared);
    x.tape[0] = make_tape(tmpl, population::kDefaultDensityFemale);
    x.tape[1] = make_tape(tmpl, population::kDefaultDensityMale);
    const auto t0 = std::chrono::steady_clock::now();
    const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers());
    const population::TapeMeasure measure_female(shared, population::kDefaultDensityFemale);
    const population::TapeMeasure measure_male(shared, population::kDefaultDensityMale);
    const fit::BodyFitter fitter_female(model, measure_female, population::ansur_fit_items(),
                                        population::default_fit_options());
    const fit::BodyFitter fitter_male(model, measure_male, population::ansur_fit_items(), population::default_fit_options());
    std::vector<const io::AnsurSubject*> chosen;
    for (const bool male : {false, true}) {
      std::vector<const io::AnsurSubject*> g;
      for (const auto& s : x.table.subjects)
        if (s.male == male && x.split.at(s.id) == io::Split::Train) g.push_back(&s);
      for (std::size_t k = 0; k < 15; ++k) chosen.push_back(g[k * g.size() / 15]);
    }
    x.bodies.resize(chosen.size());
    auto work = [&](std::size_t first) {
      for (std::size_t i = first; i < chosen.size(); i += 2) {
        const auto* s = chosen[i];
        const auto v = population::ansur_item_values(x.table, *s);
        const auto r = (s->male ? fitter_male : fitter_female).fit({s->male, s->age_years, s->dod_race},
                                  Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
        x.bodies[i] = {make_subject(x.table, *s), body::to_body_frame(r.V, tmpl)};
      }
    };
    std::thread other(work, 1);
    work(0);
    other.join();
    x.fit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return x;
  }();
  return f;
}

const MetricRow* find(const EvalReport& r, Scenario sc, const std::string& method, const char* id, ErrorKind kind) {
  for (const auto& row : r.rows)
    if (row.scenario == sc && row.method == method && row.kind == kind &&
        measure::standard_items()[static_cast<std::size_t>(row.item)].id == id)
      return &row;
  return nullptr;
}

TEST(CiRun, FiftyTestPeopleBothBaselinesWellUnderAMinute) {
  const Fixture& f = fixture();
  std::printf("fixture: 30 train bodies fitted in %.1f s\n", f.fit_seconds);
  const auto t0 = std::chrono::steady_clock::now();
  OlsBaseline ols(f.train);
  PcaBaseline pca(f.bodies, f.tape[0], f.tape[1], PcaOptions{});
  EXPECT_EQ(pca.name(), "pca29");  // rank clamped to bodies - 1
  EvalOptions o;
  o.seed = 1;
  std::size_t calls = 0;
  const auto report = run_evaluation(o, {&ols, &pca}, split_subjects(f.table, f.split, io::Split::Test, 50),
                                     [&](std::size_t done, std::size_t total) {
                                       ++calls;
                                       EXPECT_LE(done, total);
                                       return true;
                                     });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("evaluation of 50 test people, 4 scenarios, 2 methods: %.1f s\n", seconds);
  EXPECT_LT(seconds, 30.0);
  EXPECT_EQ(calls, 200u);
  EXPECT_EQ(report.subjects, 50u);
  EXPECT_EQ(report.latency.size(), 8u);

  // OLS reproduces what it is given; the PCA body is measured, so it is off but not wildly.
  const auto* ols_a = find(report, Scenario::A, "ols", "stature", ErrorKind::Requested);
  ASSERT_NE(ols_a, nullptr);
  EXPECT_EQ(ols_a->errors.mean_abs(), 0.0);
  const auto* pca_b = find(report, Scenario::B, "pca29", "stature", ErrorKind::Requested);
  ASSERT_NE(pca_b, nullptr);
  EXPECT_EQ(pca_b->errors.failures(), 0u);
  EXPECT_LT(pca_b->errors.mean_abs(), 40.0);
  // Prediction from stature and weight: OLS on ~4000 train people is a real predictor.
  const auto* ols_b = find(report, Scenario::B, "ols", "crotch_height", ErrorKind::Unrequested);
  ASSERT_NE(ols_b, nullptr);
  EXPECT_LT(ols_b->errors.mean_abs(), 30.0);
  EXPECT_GT(ols_b->errors.mean_abs(), 1.0);
  // (a) gives every item: nothing is unrequested.
  for (const auto& row : report.rows)
    if (row.scenario == Scenario::A) {
      EXPECT_EQ(row.kind, ErrorKind::Requested);
    }

  const auto dir = std::filesystem::temp_directory_path() / ("manikin_eval_ci_" + std::to_string(::getpid()));
  write_report(report, dir.string());
  std::ifstream csv(dir / "eval_metrics.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, report.rows.size() + 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "eval_summary.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "eval_latency.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mnk::eval
