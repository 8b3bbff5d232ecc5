// Posing the template: the skeleton (joint regression + bone frames), the bone motions of a
// posture, the skinning (LBS and DQS) and the whole pose() call. Baseline in the same run: one
// pass applying a fixed 3x4 matrix to every vertex, the least any skinning can cost.
// Run: build/bench/pose_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "body/template.h"
#include "pose/pose.h"
#include "support/test_data.h"

namespace {

const mnk::body::Template& tmpl() {
  static const mnk::body::Template t = mnk::body::load_template_geometry(mnk::test::shared_dir());
  return t;
}
const mnk::pose::Poser& poser() {
  static const mnk::pose::Poser p(mnk::test::shared_dir());
  return p;
}

void BM_BaselineOneMatrixPerVertex(benchmark::State& state) {
  const std::vector<mnk::pose::Affine34> M(tmpl().mesh.V.rows(), mnk::pose::Affine34::Identity());
  for (auto _ : state) benchmark::DoNotOptimize(mnk::pose::apply_transforms(M, tmpl().mesh.V));
}
BENCHMARK(BM_BaselineOneMatrixPerVertex)->Unit(benchmark::kMillisecond);

void BM_Skeleton(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(poser().skeleton(tmpl().mesh.V));
}
BENCHMARK(BM_Skeleton)->Unit(benchmark::kMillisecond);

void BM_BoneMotionsSeated(benchmark::State& state) {
  const auto s = poser().skeleton(tmpl().mesh.V);
  const auto& seated = mnk::pose::find_posture("seated");
  for (auto _ : state) benchmark::DoNotOptimize(poser().bone_motions(s, seated, {}));
}
BENCHMARK(BM_BoneMotionsSeated)->Unit(benchmark::kMicrosecond);

void BM_Blend(benchmark::State& state) {
  const auto s = poser().skeleton(tmpl().mesh.V);
  const auto motions = poser().bone_motions(s, mnk::pose::find_posture("seated"), {});
  const auto method = static_cast<mnk::pose::Skinning>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(mnk::pose::blend_transforms(poser().body_rig().weights, motions, method));
  state.SetLabel(method == mnk::pose::Skinning::LinearBlend ? "LBS" : "DQS");
}
BENCHMARK(BM_Blend)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PoseSeated(benchmark::State& state) {
  mnk::pose::PoseOptions o;
  o.skinning = static_cast<mnk::pose::Skinning>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(poser().pose(tmpl().mesh.V, "seated", {}, o));
  state.SetLabel(o.skinning == mnk::pose::Skinning::LinearBlend ? "LBS" : "DQS");
}
BENCHMARK(BM_PoseSeated)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
