// Opening a model file of realistic size (~42 MB: the template plus, for 2 genders x 2,000
// samples, IIC stored low-rank as a float32 mean, a 64 x 120,402 row-quantized int16 basis and
// float32 coefficients, 500-value MDS spectra, body sizes, manifold coordinates and RBF weights).
// Targets (issue 8): open <= 50 ms median, resident memory after open <= 300 MB.
// In-run baselines: reading the same bytes into memory, and hashing them.
// Run: build/bench/model_file_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/mesh_io.h"
#include "resident_memory.h"
#include "manikin/manikin.h"
#include "model/model_file.h"
#include "model/model_sections.h"
#include "model/xxhash64.h"

namespace {

using namespace mnk::model;

constexpr std::uint64_t kVertices = 13380, kFaces = 26756, kEdges = 40134;
constexpr std::uint64_t kIic = 3 * kEdges;  // edge length, dihedral and torsion angle per edge
constexpr std::uint64_t kSamples = 2000, kRank = 64, kMds = 500, kSizes = 24, kManifold = 8;

std::vector<float> normal(std::mt19937& rng, std::size_t n, float sigma) {
  std::normal_distribution<float> d(0.0f, sigma);
  std::vector<float> v(n);
  for (float& x : v) x = d(rng);
  return v;
}

// Builds the synthetic model once per process, in the temporary folder.
const std::string& model_path() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() /
                           ("manikin-model-bench-" + std::to_string(::getpid()) + ".mnk")).string();
    std::mt19937 rng(42);
    ModelWriter w;
    const std::vector<double> V(kVertices * 3, 0.5);
    std::vector<std::int32_t> F(kFaces * 3);
    for (std::size_t i = 0; i < F.size(); ++i) F[i] = static_cast<std::int32_t>(i % kVertices);
    add_array(w, "template.vertices", V.data(), {kVertices, 3});
    add_array(w, "template.faces", F.data(), {kFaces, 3});
    std::vector<std::int32_t> landmarks(80);
    for (std::size_t i = 0; i < landmarks.size(); ++i) landmarks[i] = static_cast<std::int32_t>(i * 97);
    add_array(w, "landmarks", landmarks.data(), {landmarks.size()});
    add_text(w, "measure.items", "stature\nchest circumference\nwaist circumference\nhip circumference\n");
    for (const char* g : {"female", "male"}) {
      const std::string pre = std::string("gender.") + g + ".";
      add_array(w, pre + "samples.iic.mean", normal(rng, kIic, 1.0f).data(), {kIic});
      add_quant16(w, pre + "samples.iic.basis", normal(rng, kRank * kIic, 0.003f).data(), kRank, kIic);
      add_array(w, pre + "samples.iic.coeffs", normal(rng, kSamples * kRank, 1.0f).data(), {kSamples, kRank});
      add_array(w, pre + "samples.mds", normal(rng, kSamples * kMds, 1.0f).data(), {kSamples, kMds});
      add_array(w, pre + "samples.sizes", normal(rng, kSamples * kSizes, 100.0f).data(), {kSamples, kSizes});
      add_array(w, pre + "manifold.coords", normal(rng, kSamples * kManifold, 1.0f).data(), {kSamples, kManifold});
      const std::vector<float> rbf = normal(rng, kSamples * kManifold, 1.0f);
      const std::vector<double> rbf64(rbf.begin(), rbf.end());
      add_array(w, pre + "rbf.weights", rbf64.data(), {kSamples, kManifold});
    }
    add_key_values(w, kProvenanceSection, {{"format.version", "1.0"}, {"input.population.xxh64", hex64(1234)}});
    w.write(p);
    return p;
  }();
  // Registered after `path` is constructed, so it runs before `path` is destroyed.
  static const bool cleanup_registered = std::atexit([] { std::remove(model_path().c_str()); }) == 0;
  (void)cleanup_registered;
  return path;
}

using mnk::bench::vm_rss_mb;

void report(benchmark::State& state, double rss_before, double rss_open) {
  state.counters["file_MiB"] = static_cast<double>(std::filesystem::file_size(model_path())) / (1024.0 * 1024.0);
  state.counters["rss_before_MiB"] = rss_before;
  state.counters["rss_open_MiB"] = rss_open;
}

void open_bench(benchmark::State& state, Verify verify, Backing backing) {
  const std::string& path = model_path();
  const double before = vm_rss_mb();
  double open_rss = 0;
  for (auto _ : state) {
    ModelFile f = ModelFile::open(path, {verify, backing});
    benchmark::DoNotOptimize(f.sections().data());
    state.PauseTiming();
    open_rss = vm_rss_mb();
    state.ResumeTiming();
  }
  report(state, before, open_rss);
}

void BM_OpenVerifyAllMapped(benchmark::State& s) { open_bench(s, Verify::OnOpen, Backing::Map); }
void BM_OpenVerifyAllRead(benchmark::State& s) { open_bench(s, Verify::OnOpen, Backing::Read); }
void BM_OpenVerifyLazyMapped(benchmark::State& s) { open_bench(s, Verify::OnAccess, Backing::Map); }
BENCHMARK(BM_OpenVerifyAllMapped)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenVerifyAllRead)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenVerifyLazyMapped)->Unit(benchmark::kMillisecond);

// Through the public C API with default options (map, verify every section, parse provenance).
void BM_CapiOpenDefault(benchmark::State& state) {
  const std::string& path = model_path();
  const double before = vm_rss_mb();
  double open_rss = 0;
  for (auto _ : state) {
    mnk_model* m = nullptr;
    if (mnk_model_open(&m, path.c_str(), nullptr) != MNK_OK) state.SkipWithError(mnk_error_last()->message);
    state.PauseTiming();
    open_rss = vm_rss_mb();
    state.ResumeTiming();
    mnk_model_free(m);
  }
  report(state, before, open_rss);
}
BENCHMARK(BM_CapiOpenDefault)->Unit(benchmark::kMillisecond);

// Baselines: the bytes read into memory, and XXH64 over bytes already in memory.
void BM_BaselineReadFileBytes(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(mnk::io::read_file_bytes(model_path()));
}
BENCHMARK(BM_BaselineReadFileBytes)->Unit(benchmark::kMillisecond);

void BM_BaselineXxh64InMemory(benchmark::State& state) {
  const std::string bytes = mnk::io::read_file_bytes(model_path());
  for (auto _ : state) benchmark::DoNotOptimize(xxh64(bytes.data(), bytes.size()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes.size()));
}
BENCHMARK(BM_BaselineXxh64InMemory)->Unit(benchmark::kMillisecond);

// What a consumer pays to expand one gender's quantized basis to float32 (61.6 MB).
void BM_DecodeQ16Basis(benchmark::State& state) {
  const ModelFile f = ModelFile::open(model_path());
  for (auto _ : state) benchmark::DoNotOptimize(read_floats(f, "gender.female.samples.iic.basis"));
}
BENCHMARK(BM_DecodeQ16Basis)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
