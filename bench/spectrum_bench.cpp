// MDS / Laplace-Beltrami spectra of the MakeHuman body (13,380 vertices), one core.
// Baseline in the same run: the straightforward solve, one ARPACK shift-invert run below zero
// asking for all k + 2 eigenvalues at once (SingleShift). Ours: inertia-indexed spectrum
// slicing (Sliced), and the batch form over 20 bodies, cold and warm-started.
// Run: build/bench/spectrum_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "spectrum/spectrum.h"
#include "spectrum/spectrum_fixtures.h"

namespace {

using mnk::spectrum::Kind;
using mnk::spectrum::SpectrumOptions;

const mnk::TriMesh& body() {
  static const mnk::TriMesh b = mnk::test::makehuman_body();
  return b;
}

const std::vector<mnk::TriMesh>& bodies20() {
  static const std::vector<mnk::TriMesh> b = mnk::test::makehuman_sample_bodies(20);
  return b;
}

SpectrumOptions options(const benchmark::State& state, Kind kind, bool slicing) {
  SpectrumOptions o;
  o.kind = kind;
  o.k = static_cast<int>(state.range(0));
  o.slicing = slicing;
  if (state.range(1) > 0) o.slice_size = static_cast<int>(state.range(1));
  return o;
}

void report(benchmark::State& state, const mnk::spectrum::Spectrum& s) {
  state.counters["slices"] = s.stats.slices;
  state.counters["factorizations"] = s.stats.factorizations;
  state.counters["solves"] = s.stats.op_applications;
}

void BM_MdsSingleShift(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::MDS, false);
  mnk::spectrum::Spectrum s;
  for (auto _ : state) benchmark::DoNotOptimize(s = mnk::spectrum::compute_spectrum(body(), o));
  report(state, s);
}

void BM_MdsSliced(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::MDS, true);
  mnk::spectrum::Spectrum s;
  for (auto _ : state) benchmark::DoNotOptimize(s = mnk::spectrum::compute_spectrum(body(), o));
  report(state, s);
}

void BM_LbSliced(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::LaplaceBeltrami, true);
  mnk::spectrum::Spectrum s;
  for (auto _ : state) benchmark::DoNotOptimize(s = mnk::spectrum::compute_spectrum(body(), o));
  report(state, s);
}

// 20 bodies of one topology per iteration; range(2): warm start from the previous body.
void BM_MdsBatch20(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::MDS, true);
  const auto& bs = bodies20();
  int slices = 0, solves = 0;
  for (auto _ : state) {
    mnk::spectrum::SpectrumBatch batch(bs[0].F, bs[0].V.rows(), o, state.range(2) != 0);
    slices = solves = 0;
    for (const auto& b : bs) {
      const auto s = batch.compute(b.V);
      slices += s.stats.slices;
      solves += s.stats.op_applications;
      benchmark::DoNotOptimize(s.descriptor.data());
    }
  }
  state.counters["bodies_per_s"] = benchmark::Counter(20.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["slices"] = slices;
  state.counters["solves"] = solves;
}

// Args: k, slice size (0 = default).
BENCHMARK(BM_MdsSingleShift)->ArgNames({"k", "s"})->Args({100, 0})->Args({500, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MdsSliced)->ArgNames({"k", "s"})->Args({100, 0})->Args({500, 0})->Args({100, 16})->Args({500, 64})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LbSliced)->ArgNames({"k", "s"})->Args({100, 0})->Args({500, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MdsBatch20)->ArgNames({"k", "s", "warm"})->Args({100, 0, 0})->Args({100, 0, 1})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
