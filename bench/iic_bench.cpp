// IIC on the MakeHuman body: encode, blend, cold and warm decode of a blend of 10 bodies,
// with and without refinement, the direct (refactorizing) frame solve, and the linear vertex
// blend of the same 10 bodies as the baseline; /1 variants use the body subdivided once (4x faces),
// /2 twice (16x faces, warm decode only: the growth curve).
// Run: build/bench/iic_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <memory>

#include "iic/blend.h"
#include "iic/decode.h"
#include "iic/encode.h"
#include "support/makehuman_bodies.h"

namespace {

using mnk::MatrixX3d;
using mnk::MatrixX3i;

constexpr int kBodies = 10;
const std::vector<double> kWeights = {0.22, 0.16, 0.13, 0.11, 0.10, 0.09, 0.07, 0.06, 0.04, 0.02};

// 4:1 midpoint subdivision; `mid` maps each new vertex to its edge's ends so positions of all
// bodies can be subdivided the same way.
struct Subdivision {
  MatrixX3i F;
  std::vector<std::pair<int, int>> mid;
};
Subdivision subdivide(const MatrixX3i& F, Eigen::Index nv) {
  Subdivision s;
  std::map<std::pair<int, int>, int> index;
  auto m = [&](int a, int b) {
    auto key = std::minmax(a, b);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    s.mid.push_back(key);
    return index[key] = static_cast<int>(nv + static_cast<Eigen::Index>(s.mid.size()) - 1);
  };
  s.F.resize(4 * F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const int ab = m(a, b), bc = m(b, c), ca = m(c, a);
    s.F.row(4 * f) << a, ab, ca;
    s.F.row(4 * f + 1) << ab, b, bc;
    s.F.row(4 * f + 2) << ca, bc, c;
    s.F.row(4 * f + 3) << ab, bc, ca;
  }
  return s;
}

struct Data {
  std::shared_ptr<const mnk::iic::IicTopology> topo;
  MatrixX3i F;
  std::vector<MatrixX3d> bodies;
  std::vector<mnk::iic::Coordinates> coords;
  mnk::iic::Coordinates blended;
};

const Data& data(int level) {
  static std::map<int, Data> cache;
  auto it = cache.find(level);
  if (it != cache.end()) return it->second;
  Data d;
  const mnk::TriMesh& base = mnk::test::makehuman_base_body();
  d.F = base.F;
  d.bodies = mnk::test::makehuman_bodies(kBodies);
  for (int l = 0; l < level; ++l) {
    const Subdivision s = subdivide(d.F, d.bodies[0].rows());
    d.F = s.F;
    for (MatrixX3d& V : d.bodies) {
      MatrixX3d W(V.rows() + static_cast<Eigen::Index>(s.mid.size()), 3);
      W.topRows(V.rows()) = V;
      for (std::size_t k = 0; k < s.mid.size(); ++k)
        W.row(V.rows() + static_cast<Eigen::Index>(k)) = 0.5 * (V.row(s.mid[k].first) + V.row(s.mid[k].second));
      V = W;
    }
  }
  d.topo = std::make_shared<const mnk::iic::IicTopology>(d.F, d.bodies[0].rows());
  std::vector<const mnk::iic::Coordinates*> ptr;
  for (const MatrixX3d& V : d.bodies) d.coords.push_back(mnk::iic::encode(d.topo->topology(), V));
  for (const auto& c : d.coords) ptr.push_back(&c);
  d.blended = mnk::iic::blend(ptr, kWeights);
  return cache.emplace(level, std::move(d)).first->second;
}

void set_size_label(benchmark::State& state, const Data& d) {
  state.counters["faces"] = static_cast<double>(d.F.rows());
}

void BM_LinearVertexBlend(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    MatrixX3d V = kWeights[0] * d.bodies[0];
    for (int k = 1; k < kBodies; ++k) V += kWeights[static_cast<std::size_t>(k)] * d.bodies[static_cast<std::size_t>(k)];
    benchmark::DoNotOptimize(V.data());
  }
  set_size_label(state, d);
}
BENCHMARK(BM_LinearVertexBlend)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Encode(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(mnk::iic::encode(d.topo->topology(), d.bodies[0]).data());
  set_size_label(state, d);
}
BENCHMARK(BM_Encode)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_BlendIic(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  std::vector<const mnk::iic::Coordinates*> ptr;
  for (const auto& c : d.coords) ptr.push_back(&c);
  for (auto _ : state) benchmark::DoNotOptimize(mnk::iic::blend(ptr, kWeights).data());
  set_size_label(state, d);
}
BENCHMARK(BM_BlendIic)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Precompute (topology, factorizations) + decoder + one decode.
void BM_DecodeCold(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto topo = std::make_shared<const mnk::iic::IicTopology>(d.F, d.bodies[0].rows());
    mnk::iic::Decoder dec(topo);
    benchmark::DoNotOptimize(dec.decode(d.blended).data());
  }
  set_size_label(state, d);
}
BENCHMARK(BM_DecodeCold)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void decode_warm(benchmark::State& state, const mnk::iic::DecodeOptions& opt) {
  const Data& d = data(static_cast<int>(state.range(0)));
  mnk::iic::Decoder dec(d.topo);
  mnk::iic::DecodeReport rep;
  dec.decode(d.blended, opt, {}, &rep);  // warm-up: caches, scratch memory
  // The stages' CPU time summed over the timed decodes (DecodeReport::cpu), printed per decode
  // in ms: where the time goes, and how each part grows from 1x to 4x to 16x faces.
  std::map<std::string, double> stage_ms;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dec.decode(d.blended, opt, {}, &rep).data());
    const mnk::iic::DecodeSeconds& c = rep.cpu;
    const mnk::iic::FrameSolveSeconds& f = rep.frames.cpu;
    for (const auto& [name, seconds] :
         {std::pair<const char*, double>{"rotations_ms", c.rotations}, {"propagation_ms", f.propagation},
          {"gauge_ms", f.gauge}, {"connections_ms", f.connections}, {"cg_ms", f.cg},
          {"cg_precond_ms", f.preconditioner}, {"frames_out_ms", f.output},
          {"orthonormalize_ms", c.orthonormalization}, {"vertices_ms", c.vertices},
          {"refine_ms", c.refinement}})
      stage_ms[name] += 1e3 * seconds;
  }
  for (const auto& [name, ms] : stage_ms)
    state.counters[name] = ms / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  set_size_label(state, d);
  state.counters["cg_iter"] = rep.frames.iterations;
  state.counters["gauge_steps"] = rep.frames.gauge_steps;
  state.counters["refine_iter"] = rep.refine_iterations;
  state.counters["len_err"] = rep.length_error;
  state.counters["direct"] = rep.used_direct ? 1 : 0;
}

void BM_DecodeWarm(benchmark::State& state) { decode_warm(state, {}); }
BENCHMARK(BM_DecodeWarm)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);


// With the SVD orthonormalization, as the synthesizer decodes.
void BM_DecodeWarmSvd(benchmark::State& state) {
  mnk::iic::DecodeOptions opt;
  opt.orthonormalization = mnk::iic::Orthonormalization::SVD;
  decode_warm(state, opt);
}
BENCHMARK(BM_DecodeWarmSvd)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_DecodeWarmRefine(benchmark::State& state) {
  mnk::iic::DecodeOptions opt;
  opt.refine_max_iterations = 10;
  opt.refine_epsilon = 1e-4;
  decode_warm(state, opt);
}
BENCHMARK(BM_DecodeWarmRefine)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The straightforward decoder: the eq. 4.5 system assembled and factorized for every body.
void BM_DecodeWarmDirect(benchmark::State& state) {
  mnk::iic::DecodeOptions opt;
  opt.solver = mnk::iic::FrameSolver::Direct;
  decode_warm(state, opt);
}
BENCHMARK(BM_DecodeWarmDirect)->Arg(0)->Unit(benchmark::kMillisecond);

// The preconditioner apply: the face Laplacian (factorized once per topology) solved for the
// nine right-hand sides of the frame CG.
void BM_FaceLaplacianSolve9(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  const auto& sys = d.topo->default_faces();
  const mnk::linalg::RowMatrixXd B = mnk::linalg::RowMatrixXd::Random(sys.unknowns(), 9);
  mnk::linalg::RowMatrixXd X, scratch;
  for (auto _ : state) {
    sys.solve_rows(B, X, scratch);
    benchmark::DoNotOptimize(X.data());
  }
  set_size_label(state, d);
}
BENCHMARK(BM_FaceLaplacianSolve9)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The same in single precision, as the frame CG applies it.
void BM_FaceLaplacianSolve9Single(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  const auto& sys = d.topo->default_faces();
  const mnk::linalg::RowMatrixXd B = mnk::linalg::RowMatrixXd::Random(sys.unknowns(), 9);
  mnk::linalg::RowMatrixXd X;
  mnk::linalg::SingleRows scratch;
  for (auto _ : state) {
    sys.row_solver().solve_permuted_single(B, X, scratch);
    benchmark::DoNotOptimize(X.data());
  }
  set_size_label(state, d);
}
BENCHMARK(BM_FaceLaplacianSolve9Single)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
