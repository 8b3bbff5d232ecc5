#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "mesh/validate.h"
#include "model/model_file.h"
#include "model/model_build.h"
#include "model/model_store.h"
#include "small_model_fixture.h"
#include "synth/synthesizer.h"

namespace mnk {
namespace {

TEST(ShapeModel, SmallBuildHasBothGendersAndAnExactishSampleCode) {
  const test::SmallModel* sm = test::small_model();
  if (!sm) GTEST_SKIP() << "no shared data";
  ASSERT_TRUE(sm->error.empty()) << sm->error;
  const model::ShapeModel& m = *sm->model;
  std::printf("small model: build %.1f s, basis rank %ld, max code error %.4f mm\n", sm->build_seconds,
              static_cast<long>(m.samples.rank()), m.samples.max_error_mm);
  // 40 fitted per gender; bodies the tape cannot measure completely are left out (provenance).
  for (const auto& gm : m.genders) {
    EXPECT_GE(gm.samples.size(), 30u);
    EXPECT_LE(gm.samples.size(), 40u);
  }
  EXPECT_LE(m.samples.max_error_mm, model::BuildOptions{}.basis_tolerance_mm);
  EXPECT_EQ(m.size_items.front(), "age");
  for (const auto& gm : m.genders) {
    EXPECT_GE(gm.manifold.dimension(), 1);
    EXPECT_EQ(gm.manifold.neighbors().cols(), 8);
  }
}

TEST(ShapeModel, StoreOpenStoreIsByteIdenticalAndLoadsTheSameModel) {
  const test::SmallModel* sm = test::small_model();
  if (!sm) GTEST_SKIP() << "no shared data";
  ASSERT_TRUE(sm->error.empty()) << sm->error;
  model::ModelWriter w;
  model::store_shape_model(*sm->model, w);
  const std::string bytes = w.serialize();
  const model::ModelFile f = model::ModelFile::parse(model::FileBytes::copy_of(bytes.data(), bytes.size()), "small.mnk");
  const auto loaded = model::load_shape_model(f);
  model::ModelWriter w2;
  model::store_shape_model(*loaded, w2);
  const std::string again = w2.serialize();
  ASSERT_EQ(again.size(), bytes.size());
  EXPECT_TRUE(again == bytes) << "first difference at byte "
                              << (std::mismatch(again.begin(), again.end(), bytes.begin()).first - again.begin());
  EXPECT_EQ(loaded->size_items, sm->model->size_items);
  EXPECT_EQ(loaded->samples.rank(), sm->model->samples.rank());
}

// What the pipeline guarantees today: a watertight body on the template topology, affine blend
// weights over the chosen local space, determinism. How far the requested items land from
// their values is printed, not asserted: the IIC decode of these blends currently comes out
// taller than the linear blend of the same bodies (see the issue notes), which is open work.
TEST(Synthesizer, BodyFromAFewItemsIsWatertightDeterministicAndReported) {
  const test::SmallModel* sm = test::small_model();
  if (!sm) GTEST_SKIP() << "no shared data";
  ASSERT_TRUE(sm->error.empty()) << sm->error;
  synth::Synthesizer s(sm->model);
  const auto& gm = sm->model->gender(model::Gender::Female);
  const int stature = sm->model->size_index("stature"), hip = sm->model->size_index("hip_circumference");
  synth::Request r;
  r.gender = model::Gender::Female;
  r.items = {{"stature", 0.5 * (gm.size_min[stature] + gm.size_max[stature])},
             {"hip_circumference", 0.5 * (gm.size_min[hip] + gm.size_max[hip])}};
  const synth::Result res = s.synthesize(r);
  TriMesh mesh;
  mesh.V = res.V;
  mesh.F = sm->model->faces;
  EXPECT_TRUE(validate_mesh(mesh).is_watertight);
  EXPECT_NEAR(res.weights.sum(), 1.0, 1e-9);
  EXPECT_EQ(res.samples.front(), res.local_space);
  EXPECT_DOUBLE_EQ(res.V.col(1).minCoeff(), 0.0);
  const MatrixX3d linear = s.linear_blend(res);
  for (const auto& o : res.items)
    if (o.requested)
      std::printf("%s requested %.1f achieved %.1f (IIC blend)\n", o.id.c_str(), o.requested_value, o.achieved);
  std::printf("IIC vs linear blend of the same weights: RMS vertex distance %.1f mm\n",
              std::sqrt((res.V - linear).rowwise().squaredNorm().mean()));
  const synth::Result again = s.synthesize(r);
  EXPECT_EQ(again.V, res.V);
  EXPECT_EQ(again.weights, res.weights);
}

TEST(Synthesizer, BadRequestsNameTheItem) {
  const test::SmallModel* sm = test::small_model();
  if (!sm) GTEST_SKIP() << "no shared data";
  ASSERT_TRUE(sm->error.empty()) << sm->error;
  synth::Synthesizer s(sm->model);
  synth::Request r;
  r.items = {{"stature", 9000}};
  try {
    s.synthesize(r);
    FAIL();
  } catch (const RangeError& e) {
    EXPECT_NE(std::string(e.what()).find("stature = 9000 is outside the range"), std::string::npos) << e.what();
  }
  r.items = {{"wingspan", 1}};
  EXPECT_THROW(s.synthesize(r), NotFoundError);
  r.items = {{"stature", 1600}, {"stature", 1601}};
  EXPECT_THROW(s.synthesize(r), InvalidInputError);
  r.items = {{"stature", NAN}};
  EXPECT_THROW(s.synthesize(r), InvalidInputError);
  r.items = {{"gender", 1}};
  EXPECT_THROW(s.synthesize(r), InvalidInputError);
}

}  // namespace
}  // namespace mnk
