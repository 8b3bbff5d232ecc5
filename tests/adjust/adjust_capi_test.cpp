// The C API of the adjustment: conventions (NULLs, struct versions, status codes with messages
// that name the item), wrong topology, a reached request and a refused unreached one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "manikin/manikin.h"
#include "support/test_data.h"

namespace {

struct CApi {
  mnk_template* t = nullptr;
  mnk_tape* tape = nullptr;
  mnk_adjuster* adjuster = nullptr;
  mnk_mesh* body = nullptr;
  CApi() {
    EXPECT_EQ(mnk_template_load(&t, mnk::test::shared_dir().c_str()), MNK_OK);
    EXPECT_EQ(mnk_tape_new(&tape, t, nullptr), MNK_OK);
    mnk_adjuster_options o = MNK_ADJUSTER_OPTIONS_INIT;
    o.eigenfunctions = 60;  // a smaller space: this test is about the boundary, not accuracy
    EXPECT_EQ(mnk_adjuster_new(&adjuster, t, tape, &o), MNK_OK) << mnk_error_last()->message;
    EXPECT_EQ(mnk_template_mesh(&body, t, MNK_UP_Y), MNK_OK);
  }
  ~CApi() {
    mnk_mesh_free(body);
    mnk_adjuster_free(adjuster);
    mnk_tape_free(tape);
    mnk_template_free(t);
  }
};

CApi& api() {
  static CApi a;
  return a;
}

std::string last() { return mnk_error_last()->message; }

TEST(AdjustCApi, OptionsAndRequestInitCheckTheirVersion) {
  mnk_adjuster_options o;
  EXPECT_EQ(mnk_adjuster_options_init(&o, MNK_ADJUSTER_OPTIONS_VERSION), MNK_OK);
  EXPECT_EQ(o.eigenfunctions, 120);
  EXPECT_EQ(mnk_adjuster_options_init(&o, 0), MNK_EVERSION);
  EXPECT_EQ(mnk_adjuster_options_init(&o, 99), MNK_EVERSION);
  mnk_adjust_request r;
  EXPECT_EQ(mnk_adjust_request_init(&r, MNK_ADJUST_REQUEST_VERSION), MNK_OK);
  EXPECT_DOUBLE_EQ(r.tolerance_fraction, 0.25);
  EXPECT_EQ(mnk_adjust_request_init(nullptr, MNK_ADJUST_REQUEST_VERSION), MNK_EINVAL);
  mnk_adjust_item_report ir;
  EXPECT_EQ(mnk_adjust_item_report_init(&ir, 2), MNK_EVERSION);
}

TEST(AdjustCApi, HostileArgumentsGetPreciseErrors) {
  auto& a = api();
  mnk_adjustment* adj = nullptr;
  mnk_adjust_item item{"stature", MNK_ADJUST_TARGET, NAN, 0, 0};
  mnk_adjust_request req = MNK_ADJUST_REQUEST_INIT;
  req.items = &item;
  req.item_count = 1;
  EXPECT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_EINVAL);
  EXPECT_NE(last().find("stature"), std::string::npos) << last();
  EXPECT_EQ(adj, nullptr);
  item = {"no_such_item", MNK_ADJUST_TARGET, 1700, 0, 0};
  EXPECT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_ENOTFOUND);
  EXPECT_NE(last().find("no_such_item"), std::string::npos) << last();
  item = {"stature", 7, 1700, 0, 0};
  EXPECT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_EINVAL);
  item = {"stature", MNK_ADJUST_TARGET, 1700, 0, 0};
  req.version = 42;
  EXPECT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_EVERSION);
  req.version = MNK_ADJUST_REQUEST_VERSION;
  req.items = nullptr;
  EXPECT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_EINVAL);
  req.items = &item;
  EXPECT_EQ(mnk_adjust_mesh(&adj, nullptr, a.body, &req), MNK_EINVAL);
  EXPECT_EQ(mnk_adjust_mesh(&adj, a.adjuster, nullptr, &req), MNK_EINVAL);
  EXPECT_EQ(mnk_adjuster_new(nullptr, a.t, a.tape, nullptr), MNK_EINVAL);
  mnk_adjuster* bad = nullptr;
  mnk_adjuster_options o = MNK_ADJUSTER_OPTIONS_INIT;
  o.eigenfunctions = 2;
  EXPECT_EQ(mnk_adjuster_new(&bad, a.t, a.tape, &o), MNK_ERANGE);
  EXPECT_EQ(bad, nullptr);
}

TEST(AdjustCApi, ABodyOfAnotherTopologyIsRefused) {
  auto& a = api();
  const mnk::TriMesh s = mnk::test::icosphere(2, 100.0);
  mnk_mesh* sphere = nullptr;
  ASSERT_EQ(mnk_mesh_new(&sphere, s.V.data(), static_cast<size_t>(s.V.rows()), s.F.data(),
                         static_cast<size_t>(s.F.rows())),
            MNK_OK);
  mnk_adjustment* adj = nullptr;
  EXPECT_EQ(mnk_adjust_mesh(&adj, a.adjuster, sphere, nullptr), MNK_ETOPOLOGY);
  EXPECT_NE(last().find("vertices"), std::string::npos);
  mnk_mesh_free(sphere);
}

TEST(AdjustCApi, AReachedRequestHandsOutTheBodyAndTheReport) {
  auto& a = api();
  size_t k = 0;
  ASSERT_EQ(mnk_tape_find_item(a.tape, "waist_circumference", &k), MNK_OK);
  mnk_item_value before;
  ASSERT_EQ(mnk_tape_measure(a.tape, a.body, &k, 1, &before), MNK_OK);
  mnk_adjust_item item{"waist_circumference", MNK_ADJUST_TARGET, before.value + 40, 0, 0};
  mnk_adjust_request req = MNK_ADJUST_REQUEST_INIT;
  req.items = &item;
  req.item_count = 1;
  req.unnamed = MNK_ADJUST_FREE;
  mnk_adjustment* adj = nullptr;
  ASSERT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_OK) << last();
  EXPECT_EQ(mnk_adjustment_reached(adj), 1);
  mnk_adjust_summary s = MNK_ADJUST_SUMMARY_INIT;
  ASSERT_EQ(mnk_adjustment_summary(adj, &s), MNK_OK);
  EXPECT_EQ(s.reached, 1);
  EXPECT_GT(s.max_displacement_mm, 1.0);
  EXPECT_EQ(mnk_adjustment_item_count(adj), mnk_tape_item_count(a.tape));
  mnk_adjust_item_report r = MNK_ADJUST_ITEM_REPORT_INIT;
  ASSERT_EQ(mnk_adjustment_item(adj, k, &r), MNK_OK);
  EXPECT_STREQ(r.id, "waist_circumference");
  EXPECT_EQ(r.mode, MNK_ADJUST_TARGET);
  EXPECT_NEAR(r.after, before.value + 40, r.tolerance);
  EXPECT_EQ(mnk_adjustment_item(adj, 1000, &r), MNK_EINVAL);
  mnk_mesh* out = nullptr;
  ASSERT_EQ(mnk_adjustment_mesh(&out, adj), MNK_OK);
  mnk_item_value after;
  ASSERT_EQ(mnk_tape_measure(a.tape, out, &k, 1, &after), MNK_OK);
  EXPECT_DOUBLE_EQ(after.value, r.after);  // the report is what the tape reads on the mesh
  mnk_mesh_free(out);
  mnk_adjustment_free(adj);
}

TEST(AdjustCApi, AnUnreachedRequestKeepsItsBodyUnlessPartialIsAllowed) {
  auto& a = api();
  mnk_adjust_item items[] = {{"stature", MNK_ADJUST_TARGET, 1600, 0, 0},
                             {"crotch_height", MNK_ADJUST_TARGET, 1650, 0, 0}};
  mnk_adjust_request req = MNK_ADJUST_REQUEST_INIT;
  req.items = items;
  req.item_count = 2;
  mnk_adjustment* adj = nullptr;
  ASSERT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_OK) << last();
  EXPECT_EQ(mnk_adjustment_reached(adj), 0);
  mnk_adjust_summary s = MNK_ADJUST_SUMMARY_INIT;
  mnk_adjustment_summary(adj, &s);
  ASSERT_GT(s.problem_count, 0u);
  EXPECT_NE(mnk_adjustment_problem(adj, 0), nullptr);
  EXPECT_EQ(mnk_adjustment_problem(adj, s.problem_count), nullptr);
  mnk_mesh* out = nullptr;
  EXPECT_EQ(mnk_adjustment_mesh(&out, adj), MNK_ERANGE);
  EXPECT_NE(last().find("did not reach"), std::string::npos);
  EXPECT_EQ(out, nullptr);
  mnk_adjustment_free(adj);
  req.allow_partial = 1;
  ASSERT_EQ(mnk_adjust_mesh(&adj, a.adjuster, a.body, &req), MNK_OK);
  EXPECT_EQ(mnk_adjustment_mesh(&out, adj), MNK_OK);
  mnk_mesh_free(out);
  mnk_adjustment_free(adj);
}

}  // namespace
