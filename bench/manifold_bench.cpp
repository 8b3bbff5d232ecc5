// Shape-manifold learning (thesis ch. 6) and the RBF body-size reparameterization (ch. 7).
// Run (one core):
//   OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 build/bench/manifold_bench --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true [--report | --report_only] [--sweep_csv=PATH]
// --report prints, before the timings, the Swiss-roll accuracy tables, the kernel/sigma chosen
// by LOOCV with its held-out error, and the time and memory at the model-build size;
// --sweep_csv writes the Swiss-roll sigma sweep (the data of thesis Figs. 7.2-7.3) to PATH and
// every local space's LOOCV and condition number to PATH.spaces.csv.
// On a shared machine compare the CPU column: wall time includes other processes. Thesis figures (i7 3.07 GHz,
// 2013): Swiss roll N = 800, k = 8, m = 2 in 0.267 s (LTSA 0.248 s); target here <= 30 ms.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "manifold/knn.h"
#include "manifold/shape_manifold.h"
#include "reparam/kernel_sweep.h"
#include "reparam/rbf_test_data.h"
#include "support/embedding_quality.h"
#include "support/synthetic_manifolds.h"

namespace {

using mnk::RowMatrix;
using mnk::manifold::Centering;
using mnk::manifold::ManifoldOptions;
using mnk::manifold::ShapeManifold;
namespace rp = mnk::reparam;

ManifoldOptions options(int k, int m, Centering c = Centering::Sample) {
  ManifoldOptions o;
  o.k = k;
  o.m = m;
  o.centering = c;
  return o;
}

// Swiss roll (noise 0.05) lifted into R^n with isotropic noise 0.05 in every dimension.
RowMatrix roll_in(int N, int n, std::uint64_t seed) {
  const mnk::test::ManifoldSample roll = mnk::test::swiss_roll(N, 0.0, seed);
  RowMatrix X = mnk::test::embed(roll.clean, n, seed + 1);
  mnk::test::Rng rng(seed + 2);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] += 0.05 * rng.normal();
  return X;
}

// A 10-dimensional nonlinear manifold in R^n: x_j = sin(w_j . z + b_j), z uniform in [0, 1]^10.
RowMatrix latent_manifold(int N, int n, int latent, std::uint64_t seed) {
  mnk::test::Rng rng(seed);
  Eigen::MatrixXd W(latent, n);
  Eigen::RowVectorXd b(n);
  for (Eigen::Index i = 0; i < W.size(); ++i) W.data()[i] = rng.normal();
  for (int j = 0; j < n; ++j) b[j] = 6.283185307179586 * rng.uniform();
  RowMatrix Z(N, latent);
  for (Eigen::Index i = 0; i < Z.size(); ++i) Z.data()[i] = rng.uniform();
  return ((Z * W).rowwise() + b).array().sin().matrix();
}

void BM_SwissRoll800(benchmark::State& state) {
  const RowMatrix X = mnk::test::swiss_roll(800, 0.05, 2014).X;
  const ManifoldOptions o = options(8, 2, static_cast<Centering>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ShapeManifold::learn(X, o));
  state.SetLabel(state.range(0) == 0 ? "thesis (sample offset)" : "LTSA-style (mean offset)");
}
BENCHMARK(BM_SwissRoll800)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_LearnN_n100(benchmark::State& state) {
  const RowMatrix X = roll_in(static_cast<int>(state.range(0)), 100, 7);
  for (auto _ : state) benchmark::DoNotOptimize(ShapeManifold::learn(X, options(8, 2)));
}
BENCHMARK(BM_LearnN_n100)->Arg(800)->Arg(3200)->Arg(12800)->Unit(benchmark::kMillisecond);

// The kNN step alone (the O(N^2 n) part).
void BM_KnnN_n100(benchmark::State& state) {
  const RowMatrix X = roll_in(static_cast<int>(state.range(0)), 100, 7);
  for (auto _ : state) benchmark::DoNotOptimize(mnk::manifold::knn_exact(X, 8));
}
BENCHMARK(BM_KnnN_n100)->Arg(800)->Arg(3200)->Arg(12800)->Unit(benchmark::kMillisecond);

// The size of the later model build: 3,300 bodies, descriptors of 500, m = 10, k = 30.
void BM_ModelBuildSize(benchmark::State& state) {
  const RowMatrix X = latent_manifold(3300, 500, 10, 5);
  ManifoldOptions o = options(30, 10);
  o.precompute_F = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(ShapeManifold::learn(X, o));
  state.SetLabel(o.precompute_F ? "F_i precomputed" : "weights only");
}
BENCHMARK(BM_ModelBuildSize)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

void BM_RbfSweepOneSpace_k20(benchmark::State& state) {
  const mnk::reparam::testdata::Data d = mnk::reparam::testdata::make(2000, 20, 3);
  const rp::RbfProblem problem = rp::RbfProblem::make(d.U, d.S, d.neighbors);
  const rp::SweepOptions so;  // 6 kernels x 71 sigmas (1e-2 .. 1e5, 10 per decade)
  for (auto _ : state) benchmark::DoNotOptimize(rp::sweep_kernels(problem, so, {0}));
  state.SetLabel("6 kernels x 71 sigmas");
}
BENCHMARK(BM_RbfSweepOneSpace_k20)->Unit(benchmark::kMillisecond);

void BM_RbfSweepAllSpaces_N5000_k20(benchmark::State& state) {
  const mnk::reparam::testdata::Data d = mnk::reparam::testdata::make(5000, 20, 3);
  const rp::RbfProblem problem = rp::RbfProblem::make(d.U, d.S, d.neighbors);
  const rp::SweepOptions so;
  for (auto _ : state) benchmark::DoNotOptimize(rp::sweep_kernels(problem, so));
  state.SetLabel("5000 spaces x 6 kernels x 71 sigmas");
}
BENCHMARK(BM_RbfSweepAllSpaces_N5000_k20)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

// ---- accuracy report ----

double held_out_rms(const ShapeManifold& sm, const mnk::test::ManifoldSample& held) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < held.X.rows(); ++i)
    sum += (sm.reconstruct(sm.project(held.X.row(i).transpose())) - held.clean.row(i).transpose()).squaredNorm();
  return std::sqrt(sum / static_cast<double>(held.X.rows()));
}

void swiss_roll_tables() {
  std::printf("\n== Swiss roll, N = 800, k = 8, m = 2 (affine fit of the parameters to the true coordinates) ==\n");
  std::printf("noise  seed  centering  R2(arc)  R2(height)  rho(arc)  rho(height)  held-out RMS (200 pts)\n");
  const mnk::test::ManifoldSample held = mnk::test::swiss_roll(200, 0.05, 99);
  for (double noise : {0.05, 0.1})
    for (std::uint64_t seed : {2014u, 1u, 2u, 3u, 4u, 5u}) {
      const mnk::test::ManifoldSample roll = mnk::test::swiss_roll(800, noise, seed);
      for (Centering c : {Centering::Sample, Centering::Mean}) {
        const ShapeManifold sm = ShapeManifold::learn(roll.X, options(8, 2, c));
        const mnk::test::AffineFit f = mnk::test::affine_fit(sm.parameters(), roll.truth);
        std::printf("%.2f  %4d  %-9s  %.5f  %.5f     %.5f   %.5f      %.4f\n", noise, static_cast<int>(seed),
                    c == Centering::Sample ? "sample" : "mean", f.r_squared[0], f.r_squared[1], f.spearman[0],
                    f.spearman[1], held_out_rms(sm, held));
      }
    }
}

struct HeldOut {
  RowMatrix U;
  RowMatrix S;
};

double rbf_rms(const rp::PiecewiseRbf& f, const HeldOut& h, double* nearest_rms) {
  double err = 0.0, near = 0.0;
  for (Eigen::Index i = 0; i < h.U.rows(); ++i) {
    int space = -1;
    err += (f.evaluate(h.U.row(i).transpose(), &space) - h.S.row(i).transpose()).squaredNorm();
    near += (f.problem().S.row(space) - h.S.row(i)).squaredNorm();
  }
  if (nearest_rms) *nearest_rms = std::sqrt(near / static_cast<double>(h.U.rows()));
  return std::sqrt(err / static_cast<double>(h.U.rows()));
}

// Mean over local spaces of each space's smallest LOOCV over sigma (the thesis' "average of
// minimum errors", section 7.3.2).
double mean_of_minima(const rp::SweepResult& r, rp::RbfKernel kernel) {
  double sum = 0.0;
  for (std::size_t b = 0; b < r.spaces.size(); ++b) {
    double best = INFINITY;
    for (std::size_t a = 0; a < r.rows.size(); ++a)
      if (r.rows[a].kernel == kernel && std::isfinite(r.loocv[a][b])) best = std::min(best, r.loocv[a][b]);
    sum += best;
  }
  return sum / static_cast<double>(r.spaces.size());
}

void rbf_table(const char* title, const rp::RbfProblem& problem, const HeldOut& held, const std::string& csv) {
  rp::SweepOptions so;
  so.keep_per_space = true;
  const auto t0 = std::chrono::steady_clock::now();
  const rp::SweepResult r = rp::sweep_kernels(problem, so);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!csv.empty()) {
    rp::write_sweep_csv(r, csv);
    rp::write_sweep_per_space_csv(r, csv + ".spaces.csv");
  }
  std::printf("\n== RBF reparameterization: %s (N = %d, k = %d; sweep %.2f s) ==\n", title,
              static_cast<int>(problem.Z.rows()), static_cast<int>(problem.neighbors.cols()), secs);
  std::printf("kernel                best sigma  mean LOOCV   max cond   mean of per-space minima   held-out RMS\n");
  double nearest = 0.0;
  for (rp::RbfKernel kernel : so.kernels) {
    int best = -1;
    for (std::size_t a = 0; a < r.rows.size(); ++a)
      if (r.rows[a].kernel == kernel && r.rows[a].ill_conditioned == 0 &&
          (best < 0 || r.rows[a].mean_loocv < r.rows[static_cast<std::size_t>(best)].mean_loocv))
        best = static_cast<int>(a);
    if (best < 0) {
      std::printf("%-21s (no well-conditioned sigma)\n", rp::kernel_name(kernel));
      continue;
    }
    const rp::SweepRow& row = r.rows[static_cast<std::size_t>(best)];
    const rp::PiecewiseRbf f = rp::PiecewiseRbf::fit(problem, row.kernel, row.sigma);
    std::printf("%-21s %9.4g  %10.4g  %9.3g   %10.4g                 %.4f%s\n", rp::kernel_name(kernel), row.sigma,
                row.mean_loocv, row.max_condition, mean_of_minima(r, kernel), rbf_rms(f, held, &nearest),
                best == r.best ? "   <- chosen" : "");
  }
  std::printf("nearest sample's parameter (no RBF): held-out RMS %.4f\n", nearest);
}

void rbf_reports(const std::string& csv) {
  // Swiss roll: the "body sizes" are the roll's true coordinates (arc length in cm, height in
  // mm); the parameters of held-out points come from projecting them onto the manifold.
  const mnk::test::ManifoldSample train = mnk::test::swiss_roll(800, 0.05, 2014);
  const mnk::test::ManifoldSample test_set = mnk::test::swiss_roll(200, 0.05, 99);
  const ShapeManifold sm = ShapeManifold::learn(train.X, options(8, 2));
  auto sizes = [](const RowMatrix& truth) {
    RowMatrix U = truth;
    U.col(0) *= 1.0;
    U.col(1) *= 10.0;
    return U;
  };
  HeldOut held{sizes(test_set.truth), RowMatrix(200, 2)};
  for (int i = 0; i < 200; ++i) held.S.row(i) = sm.project(test_set.X.row(i).transpose()).transpose();
  rbf_table("Swiss roll parameters from its true coordinates", rp::RbfProblem::make(sizes(train.truth), sm.parameters(), sm.neighbors()),
            held, csv);

  const mnk::reparam::testdata::Data d = mnk::reparam::testdata::make(1600, 20, 4);
  const mnk::reparam::testdata::Data h = mnk::reparam::testdata::make(400, 20, 5);
  rbf_table("smooth synthetic map R^3 -> R^2", rp::RbfProblem::make(d.U, d.S, d.neighbors), HeldOut{h.U, h.S}, "");
}

void memory_report() {
  for (bool precompute : {false, true}) {
    const RowMatrix X = latent_manifold(3300, 500, 10, 5);
    ManifoldOptions o = options(30, 10);
    o.precompute_F = precompute;
    const auto t0 = std::chrono::steady_clock::now();
    const ShapeManifold sm = ShapeManifold::learn(X, o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("\n== model-build size: N = 3300, n = 500, k = 30, m = 10, F_i %s: %.2f s, peak RSS so far %.0f MB, "
                "estimated m = %d ==\n",
                precompute ? "precomputed" : "not stored", secs, static_cast<double>(ru.ru_maxrss) / 1024.0,
                sm.dimension_estimate().estimate);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string csv;
  bool report = false, report_only = false;
  int kept = 1;
  for (int a = 1; a < argc; ++a) {
    if (std::strncmp(argv[a], "--sweep_csv=", 12) == 0) csv = argv[a] + 12;
    else if (std::strcmp(argv[a], "--report_only") == 0) report = report_only = true;
    else if (std::strcmp(argv[a], "--report") == 0) report = true;
    else argv[kept++] = argv[a];
  }
  argc = kept;
  if (report) {
    swiss_roll_tables();
    rbf_reports(csv);
    memory_report();
    std::fflush(stdout);
  }
  if (report_only) return 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
