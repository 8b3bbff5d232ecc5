// Reading the MakeHuman base mesh (19,158 vertices) and checking its body group.
// Run: build/bench/mesh_io_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "io/mesh_io.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "support/test_data.h"

namespace {

const std::string& base_bytes() {
  static const std::string bytes = mnk::io::read_file_bytes(mnk::test::makehuman_base_obj());
  return bytes;
}

void BM_ParseObjBaseMesh(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(mnk::io::parse_mesh(base_bytes(), mnk::io::Format::Obj, "base.obj"));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(base_bytes().size()));
}
BENCHMARK(BM_ParseObjBaseMesh)->Unit(benchmark::kMillisecond);

void BM_TopologyBody(benchmark::State& state) {
  const mnk::TriMesh body = mnk::extract_label(mnk::io::parse_mesh(base_bytes(), mnk::io::Format::Obj), "body");
  for (auto _ : state) benchmark::DoNotOptimize(mnk::Topology(body.F, body.V.rows()));
}
BENCHMARK(BM_TopologyBody)->Unit(benchmark::kMillisecond);

void BM_ValidateBody(benchmark::State& state) {
  const mnk::TriMesh body = mnk::extract_label(mnk::io::parse_mesh(base_bytes(), mnk::io::Format::Obj), "body");
  for (auto _ : state) benchmark::DoNotOptimize(mnk::validate_mesh(body));
}
BENCHMARK(BM_ValidateBody)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
