// The staged synthesizer gives the bodies the one-function synthesizer gave (issue 15 item 5):
// four requests covering both completions, both blends and the refinement on the committed
// default model, each body summarized by random projections of its coordinates recorded from
// the code before the split (17 significant digits). The split itself was bit-identical (1e-9 mm).
// Since issue 20 the refinement maps its steps to vertices through a precomputed float product
// basis^T L J^T instead of the basis times each step's code change (float rounding in another
// order), and the linear blend is formed in code space. Both change a coordinate by float
// rounding only: about 1e-6 of the refinement's change (tens of mm), while the samples
// themselves are float32 (6e-5 mm at 1 m). So a projection may move by at most 2e-5 mm per unit
// weight; a real change of the pipeline moves it by orders of magnitude more.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "model/model_file.h"
#include "model/model_store.h"
#include "support/shared_fixtures.h"
#include "synth/synthesizer.h"

namespace {

using namespace mnk;

using test::default_model;

std::vector<synth::Request> requests() {
  std::vector<synth::Request> out(4);
  out[0].gender = model::Gender::Female;
  out[0].items = {{"age", 34}, {"stature", 1640}, {"hip_circumference", 1010}, {"weight", 64}};
  out[1].gender = model::Gender::Male;
  out[1].items = {{"stature", 1760}, {"weight", 82}, {"age", 28}};
  out[1].completion = synth::Completion::LocalAverage;
  out[1].refine_iterations = 0;
  out[2].gender = model::Gender::Male;
  out[2].items = {{"age", 41}, {"stature", 1810}, {"weight", 95}, {"chest_circumference", 1080},
                  {"waist_circumference", 960}, {"hip_circumference", 1050}, {"crotch_height", 830}};
  out[2].blend = synth::Blend::Linear;
  out[2].refine_iterations = 2;
  out[3].gender = model::Gender::Female;  // nothing given: the completed means
  return out;
}

constexpr int kProjections = 4;

// kProjections random projections of V (uniform weights in [-1, 1], fixed seeds), and the sum of
// the weights' magnitudes (the tolerance's scale).
std::vector<double> fingerprint(const MatrixX3d& V, double& scale) {
  std::vector<double> p;
  scale = 0;
  for (int k = 0; k < kProjections; ++k) {
    std::mt19937 rng(1000u + static_cast<unsigned>(k));
    std::uniform_real_distribution<double> u(-1, 1);
    double s = 0, a = 0;
    for (Eigen::Index v = 0; v < V.rows(); ++v)
      for (int c = 0; c < 3; ++c) {
        const double w = u(rng);
        s += w * V(v, c);
        a += std::abs(w);
      }
    p.push_back(s);
    scale = a;
  }
  return p;
}

// Recorded with the one-function synthesizer (commit 6fc95ca), Release build.
const double kRecorded[4][kProjections] = {
    {-105806.09452534295, -140244.31676019679, 31634.769945983247, -17088.453271628572},
    {-109997.6200234874, -146247.44958943769, 34687.348993297855, -17568.717937163772},
    {-115894.00031040532, -156333.25621854208, 37040.585734391898, -18897.594135037503},
    {-104861.84096988062, -138968.05989816244, 31752.965054494955, -16849.951089929345},
};

constexpr double kFloatRounding = 2e-5;  // mm per coordinate, see the top of the file

TEST(SynthesizerRegression, BodiesMatchTheOneFunctionSynthesizer) {
  synth::Synthesizer s(default_model());
  const auto reqs = requests();
  for (std::size_t r = 0; r < reqs.size(); ++r) {
    const synth::Result res = s.synthesize(reqs[r]);
    double scale = 0;
    const auto p = fingerprint(res.V, scale);
    for (int k = 0; k < kProjections; ++k)
      EXPECT_NEAR(p[static_cast<std::size_t>(k)], kRecorded[r][k], kFloatRounding * scale) << "request " << r << " projection " << k;
  }
}

}  // namespace
