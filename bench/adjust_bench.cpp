// Latency of the measurement-driven adjustment (src/adjust), one thread, against the in-run
// baseline of the unadjusted synthesis (the thesis pipeline, refinement off) of the same
// requests on the model file (MANIKIN_MODEL, default the committed models/default.mnk).
// The adjustment takes the synthesized body and moves the requested items onto their values
// while keeping every other item (the "typical request"); also all 25 ANSUR II items at once
// onto a subject's values (what the population builder asks), and the per-process setup
// (eigenfunctions, reference Jacobian). Each adjustment twice: with the tape's analytic
// gradients (the default) and, as the in-run "before", with the finite-difference Jacobian at
// the reference corrected by Broyden updates (AdjusterOptions::analytic_gradients = false).
//
//   build/bench/adjust_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//                            --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "adjust/adjuster.h"
#include "body/template.h"
#include "model/model_file.h"
#include "model/model_store.h"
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

const body::Template& tmpl() {
  static const body::Template t = body::load_template(MANIKIN_DEFAULT_SHARED_DIR);
  return t;
}

std::shared_ptr<const adjust::Adjuster> make_adjuster(bool analytic) {
  const auto& t = tmpl();
  auto tape = std::make_shared<const measure::Tape>(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  auto measurer = std::make_shared<const adjust::TapeMeasurer>(tape, t.mesh.V.rows());
  auto basis = std::make_shared<const adjust::DeformationBasis>(t.mesh, t.mirror, adjust::BasisOptions{});
  adjust::AdjusterOptions o;
  o.analytic_gradients = analytic;
  return std::make_shared<const adjust::Adjuster>(measurer, basis, t.mesh, o);
}

std::shared_ptr<const adjust::Adjuster> shared_adjuster(bool analytic) {
  static const auto a = make_adjuster(true);
  static const auto fd = make_adjuster(false);
  return analytic ? a : fd;
}

// The requests of synth_bench, cycled: a woman from 4 items, a man from 3, a man from 7.
synth::Request request(int k) {
  synth::Request r;
  r.refine_iterations = 0;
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

adjust::AdjustRequest adjust_request(const synth::Request& s) {
  adjust::AdjustRequest a;
  for (const auto& [id, v] : s.items) {
    if (id == "age") continue;
    adjust::ItemRequest r;
    r.id = id;
    r.value = v;
    a.items.push_back(r);
  }
  return a;
}

struct Prepared {
  MatrixX3d V;
  adjust::AdjustRequest req;
};

const std::vector<Prepared>& prepared() {
  static const std::vector<Prepared> p = [] {
    synth::Synthesizer s(shared_model());
    std::vector<Prepared> out;
    for (int k = 0; k < 3; ++k) out.push_back({s.synthesize(request(k)).V, adjust_request(request(k))});
    return out;
  }();
  return p;
}

void BM_SynthesizeUnadjustedBaseline(benchmark::State& state) {
  synth::Synthesizer s(shared_model());
  int k = 0;
  for (auto _ : state) {
    const synth::Result r = s.synthesize(request(k++));
    benchmark::DoNotOptimize(r.V.data());
  }
}

void adjust_typical(benchmark::State& state, bool check, bool analytic) {
  const auto a = shared_adjuster(analytic);
  const auto& p = prepared();
  int k = 0, reached = 0, n = 0, iterations = 0, refreshes = 0;
  for (auto _ : state) {
    auto req = p[static_cast<std::size_t>(k % 3)].req;
    req.check_intersections = check;
    const adjust::AdjustResult r = a->adjust(p[static_cast<std::size_t>(k % 3)].V, req);
    benchmark::DoNotOptimize(r.V.data());
    reached += r.reached, iterations += r.iterations, refreshes += r.jacobian_refreshes, ++n, ++k;
  }
  state.counters["reached_share"] = static_cast<double>(reached) / n;
  state.counters["iterations"] = static_cast<double>(iterations) / n;
  state.counters["fd_refreshes"] = static_cast<double>(refreshes) / n;
}

void BM_AdjustTypical(benchmark::State& state) { adjust_typical(state, true, true); }
void BM_AdjustTypicalNoIntersectionCheck(benchmark::State& state) { adjust_typical(state, false, true); }
void BM_AdjustTypicalFiniteDifference(benchmark::State& state) { adjust_typical(state, true, false); }

// All measured items of the tape onto the values of another body (the synthesized man of
// request 2 adjusted onto the woman of request 0's measurements): the population builder's
// kind of request, every item a target.
void adjust_all_items(benchmark::State& state, bool analytic) {
  const auto a = shared_adjuster(analytic);
  const auto& p = prepared();
  std::vector<int> all;
  const auto& items = a->measurer().items();
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].measurable) all.push_back(static_cast<int>(i));
  const auto values = a->measurer().measure(p[0].V, all);
  adjust::AdjustRequest req;
  for (std::size_t k = 0; k < all.size(); ++k) {
    adjust::ItemRequest r;
    r.id = items[static_cast<std::size_t>(all[k])].id;
    r.value = values[k].value;
    req.items.push_back(r);
  }
  int reached = 0, n = 0;
  for (auto _ : state) {
    const adjust::AdjustResult r = a->adjust(p[1].V, req);
    benchmark::DoNotOptimize(r.V.data());
    reached += r.reached, ++n;
  }
  state.counters["reached_share"] = static_cast<double>(reached) / n;
}

void BM_AdjustAllItems(benchmark::State& state) { adjust_all_items(state, true); }
void BM_AdjustAllItemsFiniteDifference(benchmark::State& state) { adjust_all_items(state, false); }

void BM_AdjusterSetup(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(make_adjuster(true).get());
}
void BM_AdjusterSetupFiniteDifference(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(make_adjuster(false).get());
}

BENCHMARK(BM_SynthesizeUnadjustedBaseline)->Unit(benchmark::kMillisecond)->Iterations(6);
BENCHMARK(BM_AdjustTypical)->Unit(benchmark::kMillisecond)->Iterations(6);
BENCHMARK(BM_AdjustTypicalNoIntersectionCheck)->Unit(benchmark::kMillisecond)->Iterations(6);
BENCHMARK(BM_AdjustTypicalFiniteDifference)->Unit(benchmark::kMillisecond)->Iterations(6);
BENCHMARK(BM_AdjustAllItems)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AdjustAllItemsFiniteDifference)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AdjusterSetup)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AdjusterSetupFiniteDifference)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
