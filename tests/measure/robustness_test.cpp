// Bad bodies and bad definitions give a clear per-item status, never a crash or a silent number.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "core/error.h"
#include "measure/shapes.h"
#include "measure/tape.h"
#include "body/template.h"
#include "support/test_data.h"

namespace {

using namespace mnk::measure;
using mnk::test::landmark_near;

ItemDef kind_item(const std::string& id, Kind k) {
  ItemDef it;
  it.id = id;
  it.def.kind = k;
  return it;
}

ItemDef girth_item(const std::string& id, const std::string& anchor, double offset = 0) {
  ItemDef it = kind_item(id, Kind::Girth);
  it.def.points = {PointRef{{anchor}}};
  it.def.plane_offset = offset;
  return it;
}

TEST(Robustness, OpenMeshHasNoVolumeButStillAGirth) {
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, false);
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "a", {100, 100, 0})}),
                  {kind_item("volume", Kind::Volume), kind_item("weight", Kind::Weight), girth_item("g", "a")});
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, ItemStatus::OpenMesh);
  EXPECT_TRUE(std::isnan(r.results[0].value));
  EXPECT_NE(r.results[0].message.find("boundary edges"), std::string::npos);
  EXPECT_EQ(r.results[1].status, ItemStatus::OpenMesh);
  EXPECT_EQ(r.results[2].status, ItemStatus::Ok);
}

TEST(Robustness, PlaneThatMissesTheBody) {
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "a", {100, 100, 0})}),
                  {girth_item("above", "a", 500), girth_item("below", "a", -500)});
  const auto r = tape.measure(m.V);
  for (const auto& x : r.results) {
    EXPECT_EQ(x.status, ItemStatus::PlaneMisses) << x.message;
    EXPECT_TRUE(std::isnan(x.value));
  }
}

TEST(Robustness, AnchorFarFromEveryLoopMisses) {
  // A virtual anchor extrapolated 400 mm outside the cylinder: the slice at its height exists
  // but no loop is near it.
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  const auto p = landmark_near(m, "p", {100, 100, 0}), q = landmark_near(m, "q", {-100, 100, 0});
  Landmark far;
  far.id = "far";
  far.weights = {{p.weights[0].first, 3.0}, {q.weights[0].first, -2.0}};
  const Tape tape(m.F, m.V.rows(), LandmarkSet({far}), {girth_item("g", "far")});
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, ItemStatus::PlaneMisses) << r.results[0].message;
  EXPECT_NE(r.results[0].message.find("from the anchor"), std::string::npos);
}

TEST(Robustness, SeveralLoopsEquallyNearTheAnchor) {
  // Two separate cylinders 300 mm apart; the anchor is the mean of one point on each.
  auto a = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  auto b = a;
  b.V.col(0).array() += 300;
  mnk::TriMesh m;
  m.V.resize(a.V.rows() * 2, 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() * 2, 3);
  m.F << a.F, (b.F.array() + static_cast<int32_t>(a.V.rows())).matrix();
  ItemDef it = girth_item("g", "p");
  it.def.points = {PointRef{{"p", "q"}}};
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "p", {100, 100, 0}), landmark_near(m, "q", {200, 100, 0})}),
                  {it});
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, ItemStatus::SeveralLoops) << r.results[0].message;
  EXPECT_TRUE(std::isnan(r.results[0].value));
}

TEST(Robustness, LoopLeavingItsRegionIsReported) {
  // A torso girth whose loop reaches past its x bounds (as when an arm merges with the torso).
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  LandmarkSet L({landmark_near(m, "a", {100, 100, 0}), landmark_near(m, "side", {50, 100, 86.6})});
  ItemDef it = girth_item("g", "a");
  it.def.loop_region.hi[0] = Bound{PointRef{{"side"}}, 0.0};
  const Tape tape(m.F, m.V.rows(), L, {it});
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, ItemStatus::LoopOutsideRegion) << r.results[0].message;
  EXPECT_NE(r.results[0].message.find("merged"), std::string::npos);
}

TEST(Robustness, LandmarkOnADegenerateFace) {
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "a", {100, 100, 0})}), {girth_item("g", "a")});
  const int32_t f = tape.landmarks()[0].face;
  mnk::MatrixX3d V = m.V;
  V.row(m.F(f, 1)) = V.row(m.F(f, 0));  // collapse the face
  const auto r = tape.measure(V);
  EXPECT_EQ(r.results[0].status, ItemStatus::DegenerateLandmark);
  EXPECT_NE(r.results[0].message.find("zero area"), std::string::npos) << r.results[0].message;
}

TEST(Robustness, CoincidentPlanePointsAreDegenerate) {
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  ItemDef it = girth_item("g", "a");
  it.def.plane = PlaneKind::ThroughPoints;
  it.def.points = {PointRef{{"a"}}, PointRef{{"a"}}, PointRef{{"a"}}, PointRef{{"a"}}};
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "a", {100, 100, 0})}), {it});
  EXPECT_EQ(tape.measure(m.V).results[0].status, ItemStatus::DegenerateLandmark);
}

TEST(Robustness, SliceRunningIntoTheBoundary) {
  // An open strip: the slice through it is an open polyline.
  auto m = mnk::test::grid(20);  // z = 0 plane, x, y in [0, 1]
  m.V *= 100.0;
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "a", {50, 50, 0})}), {girth_item("g", "a")});
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, ItemStatus::LoopOpen) << r.results[0].message;
}

TEST(Robustness, SurfacePathIntoTheBoundaryOrAcrossAGap) {
  auto a = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  auto b = a;
  b.V.col(0).array() += 300;
  mnk::TriMesh m;
  m.V.resize(a.V.rows() * 2, 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() * 2, 3);
  m.F << a.F, (b.F.array() + static_cast<int32_t>(a.V.rows())).matrix();
  ItemDef it = kind_item("p", Kind::SurfacePath);
  it.def.points = {PointRef{{"p"}}, PointRef{{"q"}}};
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "p", {100, 100, 0}), landmark_near(m, "q", {200, 100, 0})}),
                  {it});
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, ItemStatus::PathNotFound) << r.results[0].message;
}

TEST(Robustness, AStrayFarVertexCostsNoUnboundedMemory) {
  // The horizontal-slice index has a bounded number of buckets whatever the body's height.
  auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  const Tape tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "a", {100, 100, 0})}), {girth_item("g", "a")});
  m.V(m.V.rows() - 1, 1) = 1e15;  // the top cap's centre
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, ItemStatus::Ok) << r.results[0].message;
  EXPECT_NEAR(r.results[0].value, 2 * M_PI * 100, 1.0);
}

TEST(Robustness, WrongSizedOrNonFiniteBody) {
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  const Tape tape(m.F, m.V.rows(), LandmarkSet{}, {kind_item("volume", Kind::Volume)});
  mnk::MatrixX3d small = m.V.topRows(10);
  EXPECT_EQ(tape.measure(small).results[0].status, ItemStatus::InvalidBody);
  mnk::MatrixX3d bad = m.V;
  bad(3, 1) = NAN;
  const auto r = tape.measure(bad);
  EXPECT_EQ(r.results[0].status, ItemStatus::InvalidBody);
  EXPECT_TRUE(std::isnan(r.results[0].value));
  EXPECT_THROW(tape.measure(m.V, {5}), mnk::InvalidInputError);
}

TEST(Robustness, DefinitionsAreCheckedAgainstTheLandmarks) {
  const auto m = mnk::test::elliptic_cylinder(100, 100, 64, 10, 200, true);
  EXPECT_THROW(Tape(m.F, m.V.rows(), LandmarkSet{}, {girth_item("g", "nowhere")}), mnk::NotFoundError);
  ItemDef bad = kind_item("d", Kind::Distance);
  bad.def.points = {PointRef{{"a"}}};
  EXPECT_THROW(Tape(m.F, m.V.rows(), LandmarkSet({landmark_near(m, "a", {100, 100, 0})}), {bad}), mnk::InvalidInputError);
  EXPECT_THROW(Tape(m.F, m.V.rows(), LandmarkSet{}, {}, DensityModel{-1}), mnk::InvalidInputError);
}

TEST(Robustness, ConcurrentMeasurementsAreIdenticalAndDeterministic) {
  const auto t = mnk::body::load_template(mnk::test::shared_dir());
  const Tape tape(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  MeasureResult a, b;
  std::thread ta([&] { a = tape.measure(t.mesh.V); });
  std::thread tb([&] { b = tape.measure(t.mesh.V); });
  ta.join();
  tb.join();
  const MeasureResult c = tape.measure(t.mesh.V);
  for (std::size_t k = 0; k < a.results.size(); ++k) {
    EXPECT_EQ(a.results[k].status, b.results[k].status);
    if (a.results[k].status != ItemStatus::Ok) continue;
    EXPECT_EQ(a.results[k].value, b.results[k].value) << tape.items()[k].id;  // bitwise
    EXPECT_EQ(a.results[k].value, c.results[k].value) << tape.items()[k].id;
  }
}

}  // namespace
