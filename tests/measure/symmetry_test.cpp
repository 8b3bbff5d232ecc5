// Left/right agreement on the symmetric template: every item taken on the left (_l landmarks)
// is taken again with the mirrored definition (_r landmarks) and must agree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "body/template.h"
#include "measure/tape.h"
#include "measure/sided_landmarks.h"
#include "support/test_data.h"

namespace {

using namespace mnk::measure;

using mnk::test::mirror;

// The mirrored definition, or false when the item names no sided landmark.
bool mirrored(ItemDef& item) {
  bool changed = false;
  Definition& d = item.def;
  for (auto& p : d.points) changed |= mirror(p);
  for (int a = 0; a < 3; ++a) changed |= mirror(d.region.lo[a].point) | mirror(d.region.hi[a].point);
  changed |= mirror(d.range_lo.point) | mirror(d.range_hi.point);
  // A region bounded in x by the left side becomes bounded by the right side: swap lo and hi.
  if (!d.region.lo[0].point.landmarks.empty() || !d.region.hi[0].point.landmarks.empty()) {
    std::swap(d.region.lo[0], d.region.hi[0]);
    std::swap(d.region.lo[0].offset, d.region.hi[0].offset);  // margins keep their sign
  }
  for (int a = 0; a < 3; ++a) changed |= mirror(d.loop_region.lo[a].point) | mirror(d.loop_region.hi[a].point);
  if (!d.loop_region.lo[0].point.landmarks.empty() || !d.loop_region.hi[0].point.landmarks.empty()) {
    std::swap(d.loop_region.lo[0], d.loop_region.hi[0]);
    std::swap(d.loop_region.lo[0].offset, d.loop_region.hi[0].offset);  // margins keep their sign
  }
  d.clip_side = -d.clip_side;
  return changed;
}

TEST(Symmetry, LeftAndRightItemsAgreeOnTheTemplate) {
  const auto t = mnk::body::load_template(mnk::test::shared_dir());
  std::vector<ItemDef> items;
  for (const auto& it : standard_items()) {
    ItemDef m = it;
    if (!mirrored(m)) continue;
    items.push_back(it);
    items.push_back(m);
  }
  ASSERT_GE(items.size(), 20u);
  const Tape tape(t.mesh.F, t.mesh.V.rows(), t.landmarks, items);
  const auto r = tape.measure(t.mesh.V);
  for (std::size_t k = 0; k < items.size(); k += 2) {
    const double l = r.results[k].value, rr = r.results[k + 1].value;
    ASSERT_EQ(r.results[k].status, ItemStatus::Ok) << items[k].id;
    ASSERT_EQ(r.results[k + 1].status, ItemStatus::Ok) << items[k].id << " (right)";
    std::printf("%-30s left %9.3f right %9.3f  diff %7.3f\n", items[k].id.c_str(), l, rr, l - rr);
    // The mesh is mirror-symmetric to 0.01 mm, but its triangulation is not (quads are split from
    // their first corner on both sides), so slices and paths differ slightly: well inside ISO.
    EXPECT_NEAR(l, rr, 0.5) << items[k].id;
  }
}

}  // namespace
