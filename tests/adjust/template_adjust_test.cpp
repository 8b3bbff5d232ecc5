// The adjustment on the template: each ANSUR II item alone onto the female mean +2 sd and -2 sd
// (50 requests), every other item kept (those sharing a surface-path segment with it left free:
// they are sums of the same segments, so keeping them would forbid the change by definition).
// Every request either reaches its target (0.25 x ISO) with every kept item within its ISO limit and
// no crossing, or says that it did not, naming the item and the miss: never a silent miss.
// The number reached must not fall below what docs/adjustment.md records.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "adjust_fixture.h"
#include "population/ansur_items.h"

namespace {

using namespace mnk::adjust;
using mnk::test::adjust_fixture;

// docs/adjustment.md, "Each item alone": reached on this machine's build of the tape and basis.
constexpr int kRecordedReached = 38;  // 37 before the approximate path gradients and the damping

bool shares_segment(const std::string& a, const std::string& b) {
  static const std::map<std::string, std::set<int>> segments = {
      {"spine_to_shoulder", {0}},         {"spine_to_elbow", {0, 1}},          {"arm_length_spine_wrist", {0, 1, 2}},
      {"arm_length_shoulder_wrist", {1, 2}}, {"arm_length_shoulder_elbow", {1}}};
  if (!segments.count(a) || !segments.count(b)) return false;
  for (int s : segments.at(a))
    if (segments.at(b).count(s)) return true;
  return false;
}

TEST(TemplateAdjust, EachItemAloneOntoPlusMinusTwoSdIsReachedOrReported) {
  const auto& f = adjust_fixture();
  const auto& items = f.adjuster->measurer().items();
  int reached = 0, cases = 0;
  for (const auto& item : mnk::population::ansur_items()) {
    const auto& st = mnk::test::ansur_female_stats().at(item.id);
    for (double z : {2.0, -2.0}) {
      AdjustRequest req;
      ItemRequest r;
      r.id = item.id;
      r.value = st.mean + z * st.sd;
      req.items.push_back(r);
      for (const auto& info : items)
        if (info.id != r.id && shares_segment(info.id, r.id)) req.items.push_back({info.id, ItemMode::Free, NAN, 0, 0});
      const AdjustResult res = f.adjuster->adjust(f.tmpl.mesh.V, req);
      ++cases;
      const int k = f.adjuster->measurer().find(r.id);
      const ItemReport& ir = res.items[static_cast<std::size_t>(k)];
      if (res.reached) {
        ++reached;
        EXPECT_NEAR(ir.after, r.value, ir.tolerance) << r.id;
        for (std::size_t i = 0; i < items.size(); ++i) {
          const ItemReport& o = res.items[i];
          if (o.mode != ItemMode::Keep) continue;
          const double limit = items[i].iso_limit > 0 ? items[i].iso_limit : 1.0;
          EXPECT_NEAR(o.after, o.before, limit) << o.id << " moved while " << r.id << " was adjusted";
        }
        EXPECT_EQ(res.intersections_introduced, 0);
        EXPECT_TRUE(res.problems.empty());
      } else {
        // Not reached: the report says which item missed and by how much, or that it crossed.
        ASSERT_FALSE(res.problems.empty()) << r.id;
        bool named = res.intersections_introduced > 0;
        for (std::size_t i = 0; i < items.size(); ++i)
          if (!res.items[i].reached) named = named || res.items[i].note.find("got") != std::string::npos;
        EXPECT_TRUE(named) << r.id << ": " << res.problems[0];
        std::printf("not reached: %s %+g sd: %s\n", r.id.c_str(), z, res.problems[0].c_str());
      }
    }
  }
  std::printf("reached %d of %d\n", reached, cases);
  EXPECT_GE(reached, kRecordedReached);
}

TEST(TemplateAdjust, SeveralTargetsAtOnceStaySymmetric) {
  const auto& f = adjust_fixture();
  AdjustRequest req;
  for (const auto& [id, v] : std::vector<std::pair<std::string, double>>{
           {"stature", 1700}, {"waist_circumference", 820}, {"hip_circumference", 990}}) {
    ItemRequest r;
    r.id = id;
    r.value = v;
    req.items.push_back(r);
  }
  const AdjustResult res = f.adjuster->adjust(f.tmpl.mesh.V, req);
  ASSERT_TRUE(res.reached) << res.problems.front();
  // Left/right symmetric: each vertex's mirror partner sits at the mirrored place.
  double worst = 0;
  const auto& m = f.tmpl.mirror;
  for (Eigen::Index v = 0; v < res.V.rows(); ++v) {
    const Eigen::RowVector3d a = res.V.row(v), b = res.V.row(m[static_cast<std::size_t>(v)]);
    worst = std::max(worst, (a - Eigen::RowVector3d(-b.x(), b.y(), b.z())).norm());
  }
  const auto& T = f.tmpl.mesh.V;
  double template_worst = 0;
  for (Eigen::Index v = 0; v < T.rows(); ++v) {
    const Eigen::RowVector3d a = T.row(v), b = T.row(m[static_cast<std::size_t>(v)]);
    template_worst = std::max(template_worst, (a - Eigen::RowVector3d(-b.x(), b.y(), b.z())).norm());
  }
  EXPECT_LT(worst, template_worst + 0.01);
}

}  // namespace
