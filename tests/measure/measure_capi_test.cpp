// The measurement and render C API (manikin/measure.h, manikin/render.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "manikin/manikin.h"
#include "support/test_data.h"

namespace {

struct MeasureCapi : testing::Test {
  mnk_template* tmpl = nullptr;
  mnk_tape* tape = nullptr;
  mnk_mesh* body = nullptr;
  void SetUp() override {
    ASSERT_EQ(mnk_template_load(&tmpl, mnk::test::shared_dir().c_str()), MNK_OK) << mnk_error_last()->message;
    ASSERT_EQ(mnk_tape_new(&tape, tmpl, nullptr), MNK_OK) << mnk_error_last()->message;
    ASSERT_EQ(mnk_template_mesh(&body, tmpl, MNK_UP_Y), MNK_OK);
  }
  void TearDown() override {
    mnk_mesh_free(body);
    mnk_tape_free(tape);
    mnk_template_free(tmpl);
  }
};

TEST_F(MeasureCapi, ListsTheItems) {
  ASSERT_EQ(mnk_tape_item_count(tape), 29u);
  size_t hip = 0;
  ASSERT_EQ(mnk_tape_find_item(tape, "hip_circumference", &hip), MNK_OK);
  mnk_item_info info;
  ASSERT_EQ(mnk_tape_item_info(tape, hip, &info), MNK_OK);
  EXPECT_STREQ(info.unit, "mm");
  EXPECT_STREQ(info.ansur_column, "buttockcircumference");
  EXPECT_STREQ(info.iso_class, "large girth");
  EXPECT_EQ(info.iso_limit_mm, 9.0);
  EXPECT_EQ(mnk_tape_find_item(tape, "no_such_item", &hip), MNK_ENOTFOUND);
  EXPECT_NE(std::string(mnk_error_last()->message).find("no_such_item"), std::string::npos);
  EXPECT_EQ(mnk_tape_item_info(tape, 29, &info), MNK_ERANGE);
}

TEST_F(MeasureCapi, MeasuresAllOrChosenItems) {
  std::vector<mnk_item_value> all(mnk_tape_item_count(tape));
  ASSERT_EQ(mnk_tape_measure(tape, body, nullptr, all.size(), all.data()), MNK_OK);
  size_t stature = 0, gender = 0;
  mnk_tape_find_item(tape, "stature", &stature);
  mnk_tape_find_item(tape, "gender", &gender);
  EXPECT_EQ(all[stature].status, MNK_ITEM_OK);
  EXPECT_NEAR(all[stature].value, 1665.9, 0.1);
  EXPECT_EQ(all[gender].status, MNK_ITEM_NOT_MEASURED);
  EXPECT_TRUE(std::isnan(all[gender].value));
  EXPECT_GT(std::strlen(all[gender].message), 0u);

  const size_t chosen[] = {stature, stature};
  mnk_item_value two[2];
  ASSERT_EQ(mnk_tape_measure(tape, body, chosen, 2, two), MNK_OK);
  EXPECT_EQ(two[1].value, all[stature].value);
  const size_t bad[] = {99};
  EXPECT_EQ(mnk_tape_measure(tape, body, bad, 1, two), MNK_ERANGE);
  EXPECT_EQ(mnk_tape_measure(tape, body, nullptr, 3, two), MNK_EINVAL);
}

TEST_F(MeasureCapi, WrongBodyIsAPerItemStatus) {
  const double v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const int32_t f[] = {0, 1, 2};
  mnk_mesh* tri = nullptr;
  ASSERT_EQ(mnk_mesh_new(&tri, v, 3, f, 1), MNK_OK);
  std::vector<mnk_item_value> all(mnk_tape_item_count(tape));
  ASSERT_EQ(mnk_tape_measure(tape, tri, nullptr, all.size(), all.data()), MNK_OK);
  for (const auto& x : all) EXPECT_EQ(x.status, MNK_ITEM_INVALID_BODY);
  size_t needed = 0;
  EXPECT_EQ(mnk_tape_landmark_positions(tape, tri, nullptr, 0, &needed), MNK_ETOPOLOGY);
  mnk_mesh_free(tri);
  EXPECT_STREQ(mnk_item_status_string(MNK_ITEM_SEVERAL_LOOPS), "several loops");
  EXPECT_STREQ(mnk_item_status_string(42), "unknown item status");
}

TEST_F(MeasureCapi, LandmarksAndTheirPositions) {
  const size_t n = mnk_template_landmark_count(tmpl);
  ASSERT_GT(n, 40u);
  size_t needed = 0;
  EXPECT_EQ(mnk_tape_landmark_positions(tape, body, nullptr, 0, &needed), MNK_EBUFS);
  EXPECT_EQ(needed, 3 * n);
  std::vector<double> p(needed);
  ASSERT_EQ(mnk_tape_landmark_positions(tape, body, p.data(), p.size(), &needed), MNK_OK);
  for (size_t i = 0; i < n; ++i) {
    mnk_landmark_info info;
    ASSERT_EQ(mnk_template_landmark(tmpl, i, &info), MNK_OK);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(info.position[k], p[3 * i + k], 1e-9) << info.id;
  }
  mnk_landmark_info info;
  EXPECT_EQ(mnk_template_landmark(tmpl, n, &info), MNK_ERANGE);
}

TEST_F(MeasureCapi, ZUpMeshAndDensity) {
  mnk_mesh* z = nullptr;
  ASSERT_EQ(mnk_template_mesh(&z, tmpl, MNK_UP_Z), MNK_OK);
  mnk_mesh_report r = MNK_MESH_REPORT_INIT;
  mnk_mesh_validate(z, &r);
  EXPECT_NEAR(r.bbox_max[2], 1665.9, 0.1);
  EXPECT_NEAR(r.bbox_min[2], 0.0, 1e-9);
  mnk_mesh_free(z);
  EXPECT_EQ(mnk_template_mesh(&z, tmpl, 7), MNK_EINVAL);

  mnk_tape_options o;
  ASSERT_EQ(mnk_tape_options_init(&o, MNK_TAPE_OPTIONS_VERSION), MNK_OK);
  o.density_kg_per_l = 2.0;
  mnk_tape* heavy = nullptr;
  ASSERT_EQ(mnk_tape_new(&heavy, tmpl, &o), MNK_OK);
  size_t w = 0;
  mnk_tape_find_item(tape, "weight", &w);
  mnk_item_value a, b;
  mnk_tape_measure(tape, body, &w, 1, &a);
  mnk_tape_measure(heavy, body, &w, 1, &b);
  EXPECT_NEAR(b.value, 2 * a.value, 1e-9);
  mnk_tape_free(heavy);
  o.density_kg_per_l = 0;
  EXPECT_EQ(mnk_tape_new(&heavy, tmpl, &o), MNK_EINVAL);
  EXPECT_EQ(heavy, nullptr);
}

TEST_F(MeasureCapi, RendersToPng) {
  const std::string path = testing::TempDir() + "/manikin_capi_render.png";
  mnk_render_options ro;
  ASSERT_EQ(mnk_render_options_init(&ro, MNK_RENDER_OPTIONS_VERSION), MNK_OK);
  ro.view = MNK_VIEW_SIDE;
  ro.height = 200;
  const double dot[] = {0, 1000, 100};
  ro.points = dot;
  ro.n_points = 1;
  EXPECT_EQ(mnk_render_png(body, path.c_str(), &ro), MNK_OK) << mnk_error_last()->message;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  std::remove(path.c_str());
  ro.view = 5;
  EXPECT_EQ(mnk_render_png(body, path.c_str(), &ro), MNK_EINVAL);
  mnk_template* missing = nullptr;
  EXPECT_EQ(mnk_template_load(&missing, "/nonexistent"), MNK_EIO);
  EXPECT_EQ(missing, nullptr);
}

}  // namespace
