// MDS / Laplace-Beltrami spectra of the MakeHuman body (13,380 vertices), one core.
// Baseline in the same run: the straightforward solve, one ARPACK shift-invert run below zero
// asking for all k + 2 eigenvalues at once (SingleShift). Ours: inertia-indexed spectrum
// slicing (Sliced; tol:9 is the former default tolerance 1e-9), and the batch form over 20
// bodies, cold and warm-started. Sliced rows report max_rel_err, the largest relative
// eigenvalue difference from a machine-precision (tol = 0) solve made in the same run.
// Where the time goes: ShiftedFactorize, ShiftedSolve (one LDL' and one solve at a shift inside
// the spectrum) and ArpackDenseWork (ARPACK alone, with a diagonal operator).
// Run: build/bench/spectrum_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "linalg/sparse_ldlt.h"
#include "linalg/symmetric_eigs.h"
#include "spectrum/spectrum.h"
#include "spectrum/spectrum_fixtures.h"

namespace {

using mnk::spectrum::Kind;
using mnk::spectrum::SpectrumOptions;

const mnk::TriMesh& body() {
  static const mnk::TriMesh b = mnk::test::makehuman_base_body();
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
  if (state.range(2) > 0) o.tol = std::pow(10.0, -static_cast<double>(state.range(2)));
  return o;
}

// The eigenvalues of the body at machine-precision tolerance (tol = 0), once per k and process:
// the reference for the error of the timed solves.
const Eigen::VectorXd& tight_reference(int k) {
  static std::map<int, Eigen::VectorXd> cache;
  auto it = cache.find(k);
  if (it == cache.end()) {
    SpectrumOptions o;
    o.k = k;
    o.tol = 0.0;
    it = cache.emplace(k, mnk::spectrum::compute_spectrum(body(), o).eigenvalues).first;
  }
  return it->second;
}

// Max relative eigenvalue difference from the tight reference (lambda_2 .. lambda_{k+2};
// lambda_1 = 0 has no relative error).
double max_relative_error(const mnk::spectrum::Spectrum& s, int k) {
  const Eigen::VectorXd& ref = tight_reference(k);
  const Eigen::Index m = ref.size() - 1;
  return ((s.eigenvalues.tail(m) - ref.tail(m)).array().abs() / ref.tail(m).array()).maxCoeff();
}

void report(benchmark::State& state, const mnk::spectrum::Spectrum& s) {
  state.counters["slices"] = s.stats.slices;
  state.counters["factorizations"] = s.stats.factorizations;
  state.counters["solves"] = s.stats.op_applications;
  state.counters["restarts"] = s.stats.restarts;
}

void BM_MdsSingleShift(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::MDS, false);
  mnk::spectrum::Spectrum s;
  for (auto _ : state) benchmark::DoNotOptimize(s = mnk::spectrum::compute_spectrum(body(), o));
  report(state, s);
}

void BM_MdsSliced(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::MDS, true);
  tight_reference(o.k);  // outside the timing
  mnk::spectrum::Spectrum s;
  for (auto _ : state) benchmark::DoNotOptimize(s = mnk::spectrum::compute_spectrum(body(), o));
  report(state, s);
  state.counters["max_rel_err"] = max_relative_error(s, o.k);
}

void BM_LbSliced(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::LaplaceBeltrami, true);
  mnk::spectrum::Spectrum s;
  for (auto _ : state) benchmark::DoNotOptimize(s = mnk::spectrum::compute_spectrum(body(), o));
  report(state, s);
}

// 20 bodies of one topology per iteration; range(3): warm start from the previous body.
void BM_MdsBatch20(benchmark::State& state) {
  const SpectrumOptions o = options(state, Kind::MDS, true);
  const auto& bs = bodies20();
  int slices = 0, solves = 0;
  for (auto _ : state) {
    mnk::spectrum::SpectrumBatch batch(bs[0].F, bs[0].V.rows(), o, state.range(3) != 0);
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

// Where a slice's time goes: one numeric LDL' of K - sigma M at a shift inside the spectrum,
// and one shift-invert solve through it.
struct ShiftedBody {
  mnk::Topology topo{body().F, body().V.rows()};
  mnk::spectrum::Pencil p = mnk::spectrum::build_pencil(Kind::MDS, body().V, topo);
  mnk::linalg::SparseMatrix A;
  ShiftedBody() {
    A = p.K;
    for (int i = 0; i < A.rows(); ++i) A.coeffRef(i, i) -= 0.05 * p.mass[i];  // inside the k = 500 range
  }
};

void BM_ShiftedFactorize(benchmark::State& state) {
  ShiftedBody s;
  mnk::linalg::SparseLdlt ldlt;
  ldlt.analyze(s.A);
  for (auto _ : state) ldlt.factorize(s.A);
  state.counters["negative_pivots"] = static_cast<double>(ldlt.negative_pivots());
}

void BM_ShiftedSolve(benchmark::State& state) {
  ShiftedBody s;
  mnk::linalg::SparseLdlt ldlt;
  ldlt.compute(s.A);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(s.A.rows());
  for (auto _ : state) {
    ldlt.solve_in_place(x);
    x /= x.norm();
  }
}

// ARPACK's own (dense) work per operator application at the body's size, with a diagonal
// operator whose spectrum is spread like the body's (lambda_i ~ i): time / op minus a solve.
void BM_ArpackDenseWork(benchmark::State& state) {
  const int n = static_cast<int>(body().V.rows());
  const int nev = static_cast<int>(state.range(0));
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = 1.0 / (i + 1.0 - (nev / 2 + 0.5));
  mnk::linalg::EigsOptions o;
  o.nev = nev;
  o.tol = 1e-5;
  int ops = 0;
  for (auto _ : state) {
    const auto r = mnk::linalg::eigs_shift_invert(
        n, 0.0, [&](const double* x, double* y) { for (int i = 0; i < n; ++i) y[i] = d[i] * x[i]; },
        mnk::linalg::LinearOp(), o);
    ops = r.op_applications;
  }
  state.counters["ops"] = ops;
}

// Args: k, slice size (0 = default), -log10 of the ARPACK tolerance (0 = default).
BENCHMARK(BM_MdsSingleShift)->ArgNames({"k", "s", "tol"})->Args({100, 0, 0})->Args({500, 0, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MdsSliced)->ArgNames({"k", "s", "tol"})->ArgsProduct({{100, 500}, {0}, {0, 9}})->Args({100, 16, 0})->Args({100, 52, 0})->Args({500, 16, 0})->Args({500, 52, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LbSliced)->ArgNames({"k", "s", "tol"})->Args({100, 0, 0})->Args({500, 0, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ArpackDenseWork)->ArgName("nev")->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShiftedFactorize)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShiftedSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MdsBatch20)->ArgNames({"k", "s", "tol", "warm"})->Args({100, 0, 0, 0})->Args({100, 0, 0, 1})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
