// Composing a MakeHuman body from macro variables and local sliders (issue 7: "a body in well
// under 10 ms"). Baseline in the same run: copying the neutral body, the floor of any
// composition.
#include <benchmark/benchmark.h>

#include "makehuman/body_model.h"
#include "support/test_data.h"

namespace {

using namespace mnk::makehuman;

const BodyModel& model() {
  static const BodyModel m(mnk::test::shared_dir() + "/data/makehuman-hm08", fitting_modifiers());
  return m;
}

// An interior point of every slider, so every hat function blends two anchors.
BodyParams busy_params() {
  BodyParams p;
  p.macro.gender = 0.3;
  p.macro.age = age_slider_from_years(33);
  p.macro.muscle = 0.62;
  p.macro.weight = 0.71;
  p.macro.height = 0.64;
  p.macro.proportions = 0.58;
  p.macro.african = 0.2;
  p.macro.asian = 0.1;
  p.macro.caucasian = 0.7;
  p.local.resize(model().local_count());
  for (std::size_t j = 0; j < p.local.size(); ++j) p.local[j] = (j % 2 ? 0.3 : -0.25);
  return p;
}

void BM_CopyNeutralBody(benchmark::State& state) {
  mnk::MatrixX3d V;
  for (auto _ : state) {
    V = model().neutral().V;
    benchmark::DoNotOptimize(V.data());
  }
}
BENCHMARK(BM_CopyNeutralBody)->Unit(benchmark::kMillisecond);

void BM_ComposeBody(benchmark::State& state) {
  const BodyParams p = busy_params();
  mnk::MatrixX3d V;
  for (auto _ : state) {
    model().compose(p, V);
    benchmark::DoNotOptimize(V.data());
  }
  state.counters["targets"] = static_cast<double>(macro_targets(p.macro).size() + p.local.size());
}
BENCHMARK(BM_ComposeBody)->Unit(benchmark::kMillisecond);

void BM_LoadModel(benchmark::State& state) {
  for (auto _ : state) {
    BodyModel m(mnk::test::shared_dir() + "/data/makehuman-hm08", fitting_modifiers());
    benchmark::DoNotOptimize(&m);
  }
}
BENCHMARK(BM_LoadModel)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
