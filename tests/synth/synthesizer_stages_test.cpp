// Each stage of the synthesizer on its own (synthesizer.h, "The stages of synthesize()"), on the
// committed default model.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/cpu_clock.h"
#include "core/error.h"
#include "model/model_file.h"
#include "model/model_store.h"
#include "support/shared_fixtures.h"
#include "synth/synthesizer.h"

namespace {

using namespace mnk;
using synth::Synthesizer;

using test::default_model;

synth::Request woman() {
  synth::Request r;
  r.gender = model::Gender::Female;
  r.items = {{"age", 34}, {"stature", 1640}, {"hip_circumference", 1010}, {"weight", 64}};
  return r;
}

TEST(SynthesizerStages, CheckKeepsTheOrderAndRefusesBadItems) {
  Synthesizer s(default_model());
  const auto in = s.check(woman());
  const auto& m = *default_model();
  ASSERT_EQ(in.given.size(), 4u);
  EXPECT_EQ(in.given[1], m.size_index("stature"));
  EXPECT_EQ(in.values[1], 1640);
  auto bad = woman();
  bad.items.push_back({"waist_girth", 800});
  EXPECT_THROW(s.check(bad), NotFoundError);
  bad = woman();
  bad.items.push_back({"stature", 1650});
  EXPECT_THROW(s.check(bad), InvalidInputError);
  bad = woman();
  bad.items.push_back({"gender", 0});
  EXPECT_THROW(s.check(bad), InvalidInputError);
  bad = woman();
  bad.items[1].second = 2600;
  EXPECT_THROW(s.check(bad), RangeError);
  bad = woman();
  bad.refine_iterations = 11;
  EXPECT_THROW(s.check(bad), InvalidInputError);
}

TEST(SynthesizerStages, LocalSpaceIsTheSampleWithTheGivenSizes) {
  Synthesizer s(default_model());
  const auto& gm = default_model()->gender(model::Gender::Male);
  for (int sample : {0, 17, static_cast<int>(gm.sizes.rows()) - 1}) {
    Synthesizer::Checked in;
    for (Eigen::Index k = 1; k < gm.sizes.cols(); ++k) in.given.push_back(static_cast<int>(k));
    in.values = gm.sizes.row(sample).tail(gm.sizes.cols() - 1).transpose();
    EXPECT_EQ(s.choose_local_space(gm, in), sample);
  }
}

TEST(SynthesizerStages, CompletionKeepsTheGivenItems) {
  Synthesizer s(default_model());
  const auto& gm = default_model()->gender(model::Gender::Female);
  const auto in = s.check(woman());
  const int local = s.choose_local_space(gm, in);
  for (auto c : {synth::Completion::ConditionalGaussian, synth::Completion::LocalAverage}) {
    const Eigen::VectorXd sizes = s.complete(gm, in, local, c);
    ASSERT_EQ(sizes.size(), gm.sizes.cols());
    for (std::size_t j = 0; j < in.given.size(); ++j)
      EXPECT_NEAR(sizes[in.given[j]], in.values[static_cast<Eigen::Index>(j)], 1e-9);
    EXPECT_TRUE(sizes.allFinite());
  }
  // The thesis' completion: an unrequested item is the mean over the local space.
  const Eigen::VectorXd la = s.complete(gm, in, local, synth::Completion::LocalAverage);
  const auto row = gm.manifold.neighbors().row(local);
  const int k = default_model()->size_index("chest_circumference");
  double mean = 0;
  for (Eigen::Index j = 0; j < row.size(); ++j) mean += gm.sizes(row[j], k);
  EXPECT_NEAR(la[k], mean / static_cast<double>(row.size()), 1e-9);
}

TEST(SynthesizerStages, LocalWeightsAreConvexOverTheLocalSpace) {
  Synthesizer s(default_model());
  const auto& gm = default_model()->gender(model::Gender::Female);
  const auto in = s.check(woman());
  const int local = s.choose_local_space(gm, in);
  const auto lw = s.local_weights(gm, local, s.complete(gm, in, local, synth::Completion::ConditionalGaussian));
  ASSERT_EQ(lw.samples.size(), static_cast<std::size_t>(lw.weights.size()));
  EXPECT_NEAR(lw.weights.sum(), 1.0, 1e-12);
  EXPECT_GE(lw.weights.minCoeff(), 0.0);
  EXPECT_TRUE(lw.parameter.allFinite());
}

TEST(SynthesizerStages, BlendOfOneMemberIsThatSample) {
  Synthesizer s(default_model());
  const auto& m = *default_model();
  const auto& gm = m.gender(model::Gender::Female);
  MatrixX3d sample = m.samples.body(gm.samples[5]);
  sample.col(1).array() -= sample.col(1).minCoeff();
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  const MatrixX3d linear = s.blend_and_decode(gm, {5}, one, synth::Blend::Linear);
  EXPECT_LT((linear - sample).cwiseAbs().maxCoeff(), 1e-9);
  // IIC: encode and decode one body gives it back (up to the decode's accuracy), placed as it was.
  const MatrixX3d iic = s.blend_and_decode(gm, {5}, one, synth::Blend::Iic);
  EXPECT_LT((iic - sample).rowwise().norm().maxCoeff(), 1.0);
  EXPECT_NEAR(iic.col(1).minCoeff(), 0.0, 1e-9);
}

// The members' encodings kept between bodies (issue 20) decode to the same bodies, bit for bit,
// as encodings made afresh for every body.
TEST(SynthesizerStages, CachedEncodingsDecodeToTheSameBodyAsFreshOnes) {
  Synthesizer cached(default_model());
  Synthesizer fresh(default_model(), 0);
  synth::Request man;
  man.gender = model::Gender::Male;
  man.items = {{"stature", 1760}, {"weight", 82}};
  synth::Request taller = woman();
  taller.items[1].second = 1650;  // a slider step: the same or a neighbouring local space
  for (const synth::Request& r : {woman(), man, woman(), taller, man}) {
    const synth::Result a = cached.synthesize(r);
    const synth::Result b = fresh.synthesize(r);
    ASSERT_EQ(a.samples, b.samples);
    EXPECT_EQ((a.V - b.V).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_GT(cached.encoding_cache_hits(), 10u);  // the repeated requests took theirs from the cache
  EXPECT_EQ(fresh.encoding_cache_hits(), 0u);
}

TEST(SynthesizerStages, RefinementMovesRequestedItemsTowardTheirValues) {
  Synthesizer s(default_model());
  const auto& m = *default_model();
  const auto& gm = m.gender(model::Gender::Female);
  auto req = woman();
  const auto in = s.check(req);
  const int local = s.choose_local_space(gm, in);
  const Eigen::VectorXd sizes = s.complete(gm, in, local, req.completion);
  const auto lw = s.local_weights(gm, local, sizes);
  const MatrixX3d blend = s.blend_and_decode(gm, lw.samples, lw.weights, req.blend);
  MatrixX3d V = blend;
  req.refine_iterations = 0;
  EXPECT_EQ(s.refine(gm, in, sizes, req, V), 0);
  EXPECT_EQ((V - blend).cwiseAbs().maxCoeff(), 0.0);
  req.refine_iterations = 3;
  const int steps = s.refine(gm, in, sizes, req, V);
  EXPECT_GE(steps, 1);
  EXPECT_LE(steps, 3);
  const int hip = gm.tape->find_item("hip_circumference");
  const double before = gm.tape->measure(blend, {hip}).results[0].value;
  const double after = gm.tape->measure(V, {hip}).results[0].value;
  EXPECT_LT(std::abs(after - 1010), std::abs(before - 1010));
  EXPECT_NEAR(V.col(1).minCoeff(), 0.0, 1e-9);
}

// The refinement's final reading is a reading of the body it returns, and a report that reuses
// it is the report that measures everything again.
TEST(SynthesizerStages, ReportReusesTheRefinementsFinalReading) {
  Synthesizer s(default_model());
  const auto& m = *default_model();
  const auto& gm = m.gender(model::Gender::Female);
  int reused = 0;
  for (synth::Request req : {woman(), synth::Request{}}) {
    for (int iterations : {0, 1, 3}) {
      req.refine_iterations = iterations;
      const auto in = s.check(req);
      const int local = s.choose_local_space(gm, in);
      const Eigen::VectorXd sizes = s.complete(gm, in, local, req.completion);
      const auto lw = s.local_weights(gm, local, sizes);
      MatrixX3d V = s.blend_and_decode(gm, lw.samples, lw.weights, req.blend);
      measure::MeasureResult reading;
      const int steps = s.refine(gm, in, sizes, req, V, &reading);
      if (steps == iterations) {
        EXPECT_TRUE(reading.items.empty()) << "the last step was not measured";
      }
      if (!reading.items.empty()) {
        ++reused;
        const measure::MeasureResult fresh = gm.tape->measure(V, reading.items);
        for (std::size_t j = 0; j < fresh.results.size(); ++j) {
          EXPECT_EQ(reading.results[j].status, fresh.results[j].status);
          if (fresh.results[j].status == measure::ItemStatus::Ok) {
            EXPECT_EQ(reading.results[j].value, fresh.results[j].value);
          }
        }
      }
      const auto a = s.report(gm, in, sizes, V, &reading);
      const auto b = s.report(gm, in, sizes, V);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t t = 0; t < a.size(); ++t) {
        EXPECT_EQ(a[t].status, b[t].status) << a[t].id;
        if (b[t].status == measure::ItemStatus::Ok) {
          EXPECT_EQ(a[t].achieved, b[t].achieved) << a[t].id;
        }
      }
    }
  }
  EXPECT_GT(reused, 0);  // some refinement ended on a measured body
}

// synthesize() times its stages on the thread's CPU clock; the split must account for the call.
TEST(SynthesizerStages, StageTimesSplitTheCallsCpuTime) {
  Synthesizer s(default_model());
  const double before = thread_cpu_seconds();
  const synth::Result r = s.synthesize(woman());
  const double spent = thread_cpu_seconds() - before;
  const synth::StageSeconds& t = r.stage_cpu;
  for (double stage : {t.check, t.local_space, t.completion, t.weights, t.blend_and_decode, t.refine, t.report})
    EXPECT_GE(stage, 0.0);
  EXPECT_GT(t.blend_and_decode, 0.0);  // an IIC decode takes milliseconds
  EXPECT_GT(t.report, 0.0);            // so does measuring every item
  EXPECT_LE(t.total(), spent + 1e-6);
  EXPECT_GT(t.total(), 0.9 * spent);   // nothing of substance happens outside the stages
}

TEST(SynthesizerStages, ReportHasEveryItemWithWhatWasAskedAndMeasured) {
  Synthesizer s(default_model());
  const auto& m = *default_model();
  const auto& gm = m.gender(model::Gender::Female);
  const auto in = s.check(woman());
  const MatrixX3d V = m.samples.body(gm.samples[3]);
  const Eigen::VectorXd sizes = gm.sizes.row(3).transpose();
  const auto items = s.report(gm, in, sizes, V);
  ASSERT_EQ(items.size(), m.items.size());
  const auto measured = gm.tape->measure(V);
  int requested = 0;
  for (std::size_t t = 0; t < items.size(); ++t) {
    const auto& o = items[t];
    requested += o.requested;
    if (o.id == "stature") {
      EXPECT_TRUE(o.requested);
      EXPECT_EQ(o.requested_value, 1640);
      EXPECT_EQ(o.target, sizes[m.size_index("stature")]);
    }
    if (measured.results[t].status == measure::ItemStatus::Ok) {
      EXPECT_EQ(o.achieved, measured.results[t].value);
    }
  }
  EXPECT_EQ(requested, 4);
}

}  // namespace
