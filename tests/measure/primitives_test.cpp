// The tape on shapes with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "measure/hull.h"
#include "measure/tape.h"
#include "measure/volume.h"
#include "mesh/topology.h"
#include "support/test_data.h"
#include "measure/shapes.h"

namespace {

using namespace mnk::measure;
using mnk::test::landmark_near;

ItemDef girth_item(const std::string& anchor) {
  ItemDef it;
  it.id = "girth";
  it.unit = "mm";
  it.def.kind = Kind::Girth;
  it.def.points = {PointRef{{anchor}}};
  return it;
}

ItemDef path_item(std::vector<std::string> w, bool closed = false) {
  ItemDef it;
  it.id = "path";
  it.def.kind = Kind::SurfacePath;
  for (auto& s : w) it.def.points.push_back(PointRef{{s}});
  it.def.closed = closed;
  return it;
}

double measure_one(const mnk::TriMesh& m, LandmarkSet L, ItemDef item, ItemStatus expect = ItemStatus::Ok) {
  const Tape tape(m.F, m.V.rows(), std::move(L), {std::move(item)});
  const auto r = tape.measure(m.V);
  EXPECT_EQ(r.results[0].status, expect) << r.results[0].message;
  return r.results[0].value;
}

TEST(Girth, CylinderIsTwoPiR) {
  // r = 100 mm, 128 vertices around (4.9 mm edges, finer than the body's ~8 mm), rows
  // staggered and jittered, so slices cross slanted edges at irregular spacing.
  const auto m = mnk::test::elliptic_cylinder(100, 100, 128, 30, 300, true, 0.2);
  LandmarkSet L({landmark_near(m, "a", {100, 155, 0})});
  const double g = measure_one(m, L, girth_item("a"));
  EXPECT_NEAR(g, 2 * M_PI * 100, 0.1);
}

TEST(Girth, EllipticCylinderMatchesRamanujan) {
  const double a = 150, b = 90;
  const auto m = mnk::test::elliptic_cylinder(a, b, 192, 20, 200, false, 0.2);
  LandmarkSet L({landmark_near(m, "a", {a, 95, 0})});
  const double h = std::pow(a - b, 2) / std::pow(a + b, 2);
  const double ramanujan = M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  EXPECT_NEAR(measure_one(m, L, girth_item("a")), ramanujan, 0.2);
}

TEST(Girth, ConcaveSectionGivesTheHullNotTheLoop) {
  // Outline of the union of two discs (r = 100, centres 120 apart): concave at the waist.
  const double r = 100, d = 120, alpha = std::acos(d / (2 * r));
  // Parametrize the union boundary by arc length over its two circle arcs.
  const double arc = 2 * M_PI - 2 * alpha;  // angle of each disc's outer arc
  auto outline = [=](double t) {
    const double s = t * 2 * arc;
    if (s < arc) {  // right disc, counter-clockwise from the lower to the upper waist point
      const double phi = -(M_PI - alpha) + s;
      return Eigen::Vector2d(d / 2 + r * std::cos(phi), r * std::sin(phi));
    }
    const double phi = alpha + (s - arc);  // left disc, from the upper to the lower waist point
    return Eigen::Vector2d(-d / 2 + r * std::cos(phi), r * std::sin(phi));
  };
  const auto m = mnk::test::prism(outline, 400, 10, 100, false, 0.0);
  LandmarkSet L({landmark_near(m, "a", {d / 2 + r, 55, 0})});
  const double hull = 2 * M_PI * r + 2 * d;
  const double loop_length = 2 * arc * r;
  const double g = measure_one(m, L, girth_item("a"));
  EXPECT_NEAR(g, hull, 0.3);
  EXPECT_GT(loop_length - g, 15.0);  // the loop (886 mm) is longer than the tape (868 mm)
}

TEST(Girth, TouchingThighsAreClippedAtTheMidline) {
  // The same two-disc outline, now seen as two thighs touching along x = 0: with clip_side = +1
  // the tape goes round the right disc and straight across the contact (chord from (0, -80) to
  // (0, 80)): arc 2 (pi - alpha) r plus chord 2 r sin(alpha).
  const double r = 100, d = 120, alpha = std::acos(d / (2 * r)), arc = 2 * M_PI - 2 * alpha;
  auto outline = [=](double t) {
    const double s = t * 2 * arc;
    if (s < arc) {
      const double phi = -(M_PI - alpha) + s;
      return Eigen::Vector2d(d / 2 + r * std::cos(phi), r * std::sin(phi));
    }
    const double phi = alpha + (s - arc);
    return Eigen::Vector2d(-d / 2 + r * std::cos(phi), r * std::sin(phi));
  };
  const auto m = mnk::test::prism(outline, 400, 10, 100, false, 0.0);
  LandmarkSet L({landmark_near(m, "a", {d / 2 + r, 55, 0})});
  ItemDef it = girth_item("a");
  it.def.clip_side = 1;
  EXPECT_NEAR(measure_one(m, L, it), arc * r + 2 * r * std::sin(alpha), 0.3);
  it.def.clip_side = -1;  // the anchor's loop is the whole outline; its left half is the other disc
  EXPECT_NEAR(measure_one(m, L, it), arc * r + 2 * r * std::sin(alpha), 0.3);
}

TEST(SurfacePath, CylinderHelixWithinHalfAPercent) {
  const double r = 100;
  const auto m = mnk::test::elliptic_cylinder(r, r, 160, 60, 400, true, 0.0);
  for (double turn : {0.5 * M_PI, 0.25 * M_PI}) {
    LandmarkSet L({landmark_near(m, "a", {r, 100, 0}),
                   landmark_near(m, "b", {r * std::cos(turn), 250, r * std::sin(turn)})});
    const Eigen::Vector3d a = landmark_position(L[0], m.V), b = landmark_position(L[1], m.V);
    const double dtheta = std::abs(std::atan2(b.z(), b.x()) - std::atan2(a.z(), a.x()));
    const double geodesic = std::hypot(r * dtheta, b.y() - a.y());
    const double len = measure_one(m, L, path_item({"a", "b"}));
    EXPECT_NEAR(len / geodesic, 1.0, 0.005) << "turn " << turn;
  }
}

TEST(SurfacePath, SphereGreatCircleWithinHalfAPercent) {
  const double r = 100;
  const auto m = mnk::test::icosphere(5, r);
  LandmarkSet L({landmark_near(m, "a", {r, 0, 0}), landmark_near(m, "b", {0, r * 0.6, r * 0.8}),
                 landmark_near(m, "c", {-r * 0.6, 0, -r * 0.8})});
  const Eigen::Vector3d a = landmark_position(L[0], m.V), b = landmark_position(L[1], m.V),
                        c = landmark_position(L[2], m.V);
  auto great = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    return r * std::acos(std::clamp(p.normalized().dot(q.normalized()), -1.0, 1.0));
  };
  EXPECT_NEAR(measure_one(m, L, path_item({"a", "b"})) / great(a, b), 1.0, 0.005);
  EXPECT_NEAR(measure_one(m, L, path_item({"a", "b", "c"})) / (great(a, b) + great(b, c)), 1.0, 0.005);
  EXPECT_NEAR(measure_one(m, L, path_item({"a", "b", "c"}, true)) / (great(a, b) + great(b, c) + great(c, a)), 1.0,
              0.005);
}

TEST(Volume, ClosedPrismIsExact) {
  const int n = 64;
  const double r = 100, h = 300;
  const auto m = mnk::test::prism(
      [=](double t) { return Eigen::Vector2d(r * std::cos(2 * M_PI * t), r * std::sin(2 * M_PI * t)); }, n, 7, h,
      true, 0.0, false);
  const double polygon_area = 0.5 * n * r * r * std::sin(2 * M_PI / n);
  EXPECT_NEAR(enclosed_volume(m.V, m.F), polygon_area * h, 1e-6 * polygon_area * h);
  // Moving the body does not change it.
  mnk::MatrixX3d V = m.V;
  V.col(0).array() += 1e5;
  EXPECT_NEAR(enclosed_volume(V, m.F), polygon_area * h, 1e-6 * polygon_area * h);
}

TEST(Volume, SphereAndWeightThroughTheTape) {
  const auto m = mnk::test::icosphere(5, 100);
  const double exact = 4.0 / 3.0 * M_PI * 1e6;  // mm^3 of the round sphere
  ItemDef vol;
  vol.id = "volume";
  vol.def.kind = Kind::Volume;
  ItemDef w;
  w.id = "weight";
  w.def.kind = Kind::Weight;
  const Tape tape(m.F, m.V.rows(), LandmarkSet{}, {vol, w}, DensityModel{1.05});
  const auto r = tape.measure(m.V);
  ASSERT_EQ(r.results[0].status, ItemStatus::Ok);
  EXPECT_NEAR(r.results[0].value, exact * 1e-6, 0.002 * exact * 1e-6);  // inscribed polyhedron
  EXPECT_NEAR(r.results[1].value, 1.05 * r.results[0].value, 1e-12);
  // The same tape with another density: same volume, weight scaled; the original is untouched.
  const Tape other = tape.with_density(DensityModel{0.98});
  const auto q = other.measure(m.V);
  EXPECT_EQ(q.results[0].value, r.results[0].value);
  EXPECT_NEAR(q.results[1].value, 0.98 * r.results[0].value, 1e-12);
  EXPECT_EQ(tape.measure(m.V).results[1].value, r.results[1].value);
  EXPECT_THROW(tape.with_density(DensityModel{0}), mnk::InvalidInputError);
}

TEST(Hull, SquareAndDegenerateInputs) {
  EXPECT_NEAR(convex_hull_perimeter({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}}), 4.0, 1e-12);
  EXPECT_EQ(convex_hull_perimeter({{1, 1}}), 0.0);
  EXPECT_NEAR(convex_hull_perimeter({{0, 0}, {3, 4}}), 10.0, 1e-12);
}

}  // namespace
