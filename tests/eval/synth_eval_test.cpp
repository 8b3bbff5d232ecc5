// The CI-sized evaluation of the synthesis: 50 ANSUR II test people, all four scenarios, the
// OLS baseline and the synthesis on the small shape model of the fixture "shape_model_file"
// ($MANIKIN_TEST_SHAPE_MODEL, 40 + 40 sample bodies). The small model is far from the default
// model's accuracy; the bounds below check that the pipeline and the refinement work: the
// requested stature and weight of scenario (b) are met, every person gets a body (the tape may
// miss an item on one of them), and the
// report holds the synthesis' rows and latency.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "eval/evaluation.h"
#include "eval/ols_baseline.h"
#include "eval/subjects.h"
#include "eval/synth_method.h"
#include "io/ansur_table.h"
#include "measure/items.h"
#include "model/model_file.h"
#include "model/model_store.h"
#include "support/test_data.h"

namespace mnk::eval {
namespace {

int item_index(const std::string& id) {
  const auto& items = measure::standard_items();
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].id == id) return static_cast<int>(k);
  return -1;
}

TEST(SynthEvaluation, FiftyTestPeopleAllScenarios) {
  const char* path = std::getenv("MANIKIN_TEST_SHAPE_MODEL");
  ASSERT_TRUE(path && *path) << "MANIKIN_TEST_SHAPE_MODEL is not set (ctest sets it)";
  const auto model = model::load_shape_model(model::ModelFile::open(path));
  EvalOptions o;
  o.ansur_dir = test::shared_dir() + "/data/ansur2";
  o.subjects = 50;
  SynthMethod synth(model, SynthVariant{});
  const io::AnsurTable table = io::read_ansur(o.ansur_dir);
  OlsBaseline ols(split_subjects(table, io::read_split(o.ansur_dir + "/split.csv"), io::Split::Train));
  const EvalReport r = run_evaluation(o, {&ols, &synth});
  EXPECT_EQ(r.subjects, 50u);
  EXPECT_EQ(synth.refused(), 0u) << "people outside even the widened range";
  std::size_t rows = 0;
  for (const MetricRow& row : r.rows) {
    if (row.method != "manikin") continue;
    ++rows;
    // The tape may fail on a rare body (arms merged with the chest slice), not more.
    EXPECT_LE(row.errors.failures(), 1u) << measure::standard_items()[static_cast<std::size_t>(row.item)].id;
    if (row.scenario == Scenario::B && row.kind == ErrorKind::Requested) {
      if (row.item == item_index("stature")) {
        EXPECT_LT(row.errors.mean_abs(), 4.0);  // the ISO limit
      }
      if (row.item == item_index("weight")) {
        EXPECT_LT(row.errors.mean_abs(), 1.0);  // kg
      }
    }
  }
  EXPECT_GT(rows, 100u);
  bool latency = false;
  for (const LatencyRow& l : r.latency)
    if (l.method == "manikin") latency = l.latency.count == 50 && l.latency.median_ms > 0;
  EXPECT_TRUE(latency);
}

}  // namespace
}  // namespace mnk::eval
