// The tape on the template body: all 29 items (the thesis table, on the body as given: the
// rest-pose baseline), one kind at a time, the per-topology setup, and the protocol table (the
// 93 ANSUR II items + the tape-only items), each measured on the body posed into its posture:
// posing included, and the posing of all its postures alone.
// Baseline in the same run: one pass over the faces (the enclosed volume), the least any
// whole-body measurement can cost.
// Run: build/bench/measure_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>

#include "body/protocol_tape.h"
#include "body/template.h"
#include "measure/tape.h"
#include "measure/volume.h"
#include "support/test_data.h"

namespace {

const mnk::body::Template& tmpl() {
  static const mnk::body::Template t = mnk::body::load_template(mnk::test::shared_dir());
  return t;
}

const mnk::measure::Tape& tape() {
  static const mnk::measure::Tape t(tmpl().mesh.F, tmpl().mesh.V.rows(), tmpl().landmarks);
  return t;
}

void BM_BaselineVolumePass(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(mnk::measure::enclosed_volume(tmpl().mesh.V, tmpl().mesh.F));
}
BENCHMARK(BM_BaselineVolumePass)->Unit(benchmark::kMillisecond);

void BM_TapeSetup(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(mnk::measure::Tape(tmpl().mesh.F, tmpl().mesh.V.rows(), tmpl().landmarks));
}
BENCHMARK(BM_TapeSetup)->Unit(benchmark::kMillisecond);

void BM_MeasureAll29(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(tape().measure(tmpl().mesh.V));
}
BENCHMARK(BM_MeasureAll29)->Unit(benchmark::kMillisecond);

const mnk::measure::Tape& protocol_tape() {
  static const mnk::measure::Tape t =
      mnk::body::protocol_tape(tmpl(), mnk::skeleton::load_body_rig(mnk::test::shared_dir()));
  return t;
}

// Every item of the protocol table on the template, each on its posture's mesh (posing included).
void BM_MeasureProtocolAll(benchmark::State& state) {
  state.SetLabel(std::to_string(protocol_tape().items().size()) + " items, posed");
  for (auto _ : state) benchmark::DoNotOptimize(protocol_tape().measure(tmpl().mesh.V));
}
BENCHMARK(BM_MeasureProtocolAll)->Unit(benchmark::kMillisecond);

// The same items with their gradients (the posed ones carried back through the posing): what one
// Gauss-Newton step of the protocol adjustment measures. BM_MeasureProtocolAll is its baseline.
void BM_MeasureProtocolAllWithGradients(benchmark::State& state) {
  const auto& tape = protocol_tape();
  std::vector<int> all(tape.items().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<mnk::measure::ItemGradient> g;
  for (auto _ : state) benchmark::DoNotOptimize(tape.measure_with_gradients(tmpl().mesh.V, all, g));
}
BENCHMARK(BM_MeasureProtocolAllWithGradients)->Unit(benchmark::kMillisecond);

// The posing part of the call above alone: the skeleton once, then every mesh posture the
// protocol table needs.
void BM_PoseProtocolPostures(benchmark::State& state) {
  static const auto poser = mnk::body::protocol_poser(mnk::skeleton::load_body_rig(mnk::test::shared_dir()));
  std::vector<std::string> postures;
  for (const auto& p : protocol_tape().item_mesh_postures())
    if (!p.empty() && std::find(postures.begin(), postures.end(), p) == postures.end()) postures.push_back(p);
  state.SetLabel(std::to_string(postures.size()) + " postures");
  const bool derivatives = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(poser->pose(tmpl().mesh.V, postures, derivatives));
}
// Arg 1: with each posture's derivative (what measure_with_gradients asks for).
BENCHMARK(BM_PoseProtocolPostures)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// One kind: the items of that kind only.
void BM_MeasureKind(benchmark::State& state) {
  const auto kind = static_cast<mnk::measure::Kind>(state.range(0));
  std::vector<int> items;
  for (std::size_t i = 0; i < tape().items().size(); ++i)
    if (tape().items()[i].def.kind == kind) items.push_back(static_cast<int>(i));
  state.SetLabel(std::to_string(items.size()) + " items");
  for (auto _ : state) benchmark::DoNotOptimize(tape().measure(tmpl().mesh.V, items));
}
BENCHMARK(BM_MeasureKind)
    ->ArgName("kind")
    ->Arg(static_cast<int>(mnk::measure::Kind::Girth))
    ->Arg(static_cast<int>(mnk::measure::Kind::SurfacePath))
    ->Arg(static_cast<int>(mnk::measure::Kind::Breadth))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
