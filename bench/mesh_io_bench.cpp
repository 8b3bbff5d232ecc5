// Reading the MakeHuman base mesh (19,158 vertices), checking its body group, and reading and
// writing the body (13,380 vertices, 26,756 triangles) in every format and encoding.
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

const mnk::TriMesh& body() {
  static const mnk::TriMesh b = mnk::extract_label(mnk::io::parse_mesh(base_bytes(), mnk::io::Format::Obj), "body");
  return b;
}

void BM_WriteBody(benchmark::State& state, mnk::io::Format format, mnk::io::Encoding encoding) {
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = mnk::io::format_mesh(body(), format, encoding);
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * size));
}

void BM_ReadBody(benchmark::State& state, mnk::io::Format format, mnk::io::Encoding encoding) {
  const std::string bytes = mnk::io::format_mesh(body(), format, encoding);
  for (auto _ : state) benchmark::DoNotOptimize(mnk::io::parse_mesh(bytes, format, "body"));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}

using mnk::io::Encoding;
using mnk::io::Format;
#define MNK_BODY_IO_BENCH(tag, format, encoding)                                              \
  BENCHMARK_CAPTURE(BM_ReadBody, tag, format, encoding)->Unit(benchmark::kMillisecond);  \
  BENCHMARK_CAPTURE(BM_WriteBody, tag, format, encoding)->Unit(benchmark::kMillisecond)
MNK_BODY_IO_BENCH(obj, Format::Obj, Encoding::Ascii);
MNK_BODY_IO_BENCH(ply_ascii, Format::Ply, Encoding::Ascii);
MNK_BODY_IO_BENCH(ply_binary_le, Format::Ply, Encoding::BinaryLE);
MNK_BODY_IO_BENCH(ply_binary_be, Format::Ply, Encoding::BinaryBE);
MNK_BODY_IO_BENCH(stl_ascii, Format::Stl, Encoding::Ascii);
MNK_BODY_IO_BENCH(stl_binary, Format::Stl, Encoding::BinaryLE);
MNK_BODY_IO_BENCH(off, Format::Off, Encoding::Ascii);

}  // namespace

BENCHMARK_MAIN();
