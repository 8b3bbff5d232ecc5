// Latency of a body from measurements on a model file (MANIKIN_MODEL, default the committed
// models/default.mnk), one thread: the thesis pipeline with IIC blend and refinement, against
// the in-run baseline of the linear vertex blend of the same local space. The three requests
// cycle after one warm-up body each, so the members' IIC encodings come from the synthesizer's
// cache; SynthesizeIicUncached encodes them for every body. The counters split each body's CPU
// time by stage (check and local space, completion, weights, blend and decode, refinement,
// report). Also the cost of
// opening the model (all checksums, shape-model load) and the resident memory after it.
//
//   build/bench/synth_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "model/model_file.h"
#include "model/model_store.h"
#include "resident_memory.h"
#include "synth/synthesizer.h"

namespace {

using namespace mnk;

std::string model_path() {
  const char* env = std::getenv("MANIKIN_MODEL");
  return env && *env ? env : std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
}

std::shared_ptr<const model::ShapeModel> shared_model() {
  static const auto m = model::load_shape_model(model::ModelFile::open(model_path()));
  return m;
}

// Three requests of the kind the issue names, cycled: a woman from 4 items, a man from 3, a man
// from 7.
synth::Request request(int k, synth::Blend blend) {
  synth::Request r;
  r.blend = blend;
  switch (k % 3) {
    case 0:
      r.gender = model::Gender::Female;
      r.items = {{"age", 34}, {"stature", 1640}, {"hip_circumference", 1010}, {"weight", 64}};
      break;
    case 1:
      r.gender = model::Gender::Male;
      r.items = {{"stature", 1760}, {"weight", 82}, {"age", 28}};
      break;
    default:
      r.gender = model::Gender::Male;
      r.items = {{"age", 41}, {"stature", 1810}, {"weight", 95}, {"chest_circumference", 1080},
                 {"waist_circumference", 960}, {"hip_circumference", 1050}, {"crotch_height", 830}};
  }
  return r;
}

void synthesize(benchmark::State& state, synth::Blend blend,
                std::size_t cached_encodings = synth::Synthesizer::kDefaultCachedEncodings, int refine_iterations = -1) {
  synth::Synthesizer s(shared_model(), cached_encodings);
  auto request = [&](int k, synth::Blend b) {
    synth::Request r = ::request(k, b);
    if (refine_iterations >= 0) r.refine_iterations = refine_iterations;
    return r;
  };
  // One body per request before the clock starts: the timed bodies are those of a running
  // session, whose synthesizer has built its lazy parts (and, with the cache, holds the members'
  // encodings). A fresh process's first body is bench/model_open_bench's figure.
  for (int k = 0; k < 3; ++k) s.synthesize(request(k, blend));
  const std::size_t hits_before = s.encoding_cache_hits();
  synth::StageSeconds sum;
  int k = 0, refine_steps = 0;
  for (auto _ : state) {
    const synth::Result r = s.synthesize(request(k++, blend));
    benchmark::DoNotOptimize(r.V.data());
    refine_steps += r.refine_iterations;
    const synth::StageSeconds& t = r.stage_cpu;
    sum.check += t.check, sum.local_space += t.local_space, sum.completion += t.completion;
    sum.weights += t.weights, sum.blend_and_decode += t.blend_and_decode, sum.refine += t.refine;
    sum.report += t.report;
  }
  state.counters["encodings_cached"] = static_cast<double>(s.encoding_cache_hits() - hits_before);
  // The per-stage split, CPU ms per body (the synthesizer's own clock, stage by stage).
  const double per_body_ms = 1e3 / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.counters["check_ms"] = (sum.check + sum.local_space) * per_body_ms;
  state.counters["complete_ms"] = sum.completion * per_body_ms;
  state.counters["weights_ms"] = sum.weights * per_body_ms;
  state.counters["blend_decode_ms"] = sum.blend_and_decode * per_body_ms;
  state.counters["refine_ms"] = sum.refine * per_body_ms;
  state.counters["report_ms"] = sum.report * per_body_ms;
  state.counters["refine_steps"] = refine_steps * per_body_ms / 1e3;
}

void BM_SynthesizeIic(benchmark::State& state) { synthesize(state, synth::Blend::Iic); }
// Every member encoded afresh for every body (no encoding cache): the cost of the encodings.
void BM_SynthesizeIicUncached(benchmark::State& state) { synthesize(state, synth::Blend::Iic, 0); }
// Without the adjustment (the refinement, stage 6): the in-run baseline of the adjustment's cost
// (issue 15: <= 20 ms for a typical request).
void BM_SynthesizeIicUnadjusted(benchmark::State& state) {
  synthesize(state, synth::Blend::Iic, synth::Synthesizer::kDefaultCachedEncodings, 0);
}
void BM_SynthesizeLinearBlendBaseline(benchmark::State& state) { synthesize(state, synth::Blend::Linear); }

// Throughput (issue 20 item 5): every benchmark thread runs its own synthesizer on the shared
// model, as a CAD host or `manikin generate --batch` does; items_per_second is bodies per second
// of wall time over all threads. Compare Threads(2) with Threads(1) on an otherwise idle machine.
void BM_SynthesizeIicThroughput(benchmark::State& state) {
  synth::Synthesizer s(shared_model());
  for (int k = 0; k < 3; ++k) s.synthesize(request(k, synth::Blend::Iic));
  int k = 0;
  for (auto _ : state) {
    const synth::Result r = s.synthesize(request(k++, synth::Blend::Iic));
    benchmark::DoNotOptimize(r.V.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_OpenModel(benchmark::State& state) {
  const double before = bench::vm_rss_mb();
  double after = 0;
  for (auto _ : state) {
    const auto m = model::load_shape_model(model::ModelFile::open(model_path()));
    after = bench::vm_rss_mb();
    benchmark::DoNotOptimize(m.get());
  }
  state.counters["rss_before_MiB"] = before;
  state.counters["rss_open_MiB"] = after;
}

// Open first: its resident-memory counters then see no other model in the process.
BENCHMARK(BM_OpenModel)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_SynthesizeIic)->Unit(benchmark::kMillisecond)->Iterations(12);
BENCHMARK(BM_SynthesizeIicUncached)->Unit(benchmark::kMillisecond)->Iterations(12);
BENCHMARK(BM_SynthesizeIicUnadjusted)->Unit(benchmark::kMillisecond)->Iterations(12);
BENCHMARK(BM_SynthesizeLinearBlendBaseline)->Unit(benchmark::kMillisecond)->Iterations(12);
BENCHMARK(BM_SynthesizeIicThroughput)->Unit(benchmark::kMillisecond)->Iterations(24)->Threads(1)->Threads(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
