// The tape's analytic derivatives (Tape::measure_with_gradients) against central finite
// differences: every item of the standard and the protocol tape on the template, along smooth
// displacement fields, and the kinds on primitives with known answers (a cylinder's girth, a
// sphere's volume, a height, a distance, a breadth).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "body/protocol_tape.h"
#include "body/template.h"
#include "measure/gradient.h"
#include "measure/item_builders.h"
#include "measure/shapes.h"
#include "measure/tape.h"
#include "skeleton/body_rig.h"
#include "support/smooth_field.h"
#include "support/test_data.h"

namespace {

using namespace mnk::measure;
using mnk::MatrixX3d;

using mnk::test::smooth_field;

double directional(const VertexGradient& g, const MatrixX3d& D) {
  double s = 0;
  for (std::size_t i = 0; i < g.size(); ++i) s += g.derivatives()[i].dot(D.row(g.vertices()[i]).transpose());
  return s;
}

struct Check {
  std::string id;
  double analytic, numeric;
};

// Every item of `tape` on V along `fields` smooth fields: analytic against central differences
// (step h mm along the field).
std::vector<Check> check_all(const Tape& tape, const MatrixX3d& V, int fields, double h, std::vector<std::string>* none,
                             const std::vector<int32_t>* mirror = nullptr) {
  std::vector<int> items;
  for (std::size_t i = 0; i < tape.items().size(); ++i)
    if (tape.items()[i].def.kind != Kind::Conditioning) items.push_back(static_cast<int>(i));
  std::vector<ItemGradient> g;
  const MeasureResult r0 = tape.measure_with_gradients(V, items, g);
  const MeasureResult plain = tape.measure(V, items);
  std::vector<Check> out;
  for (int f = 0; f < fields; ++f) {
    const MatrixX3d D = smooth_field(V, 17u + static_cast<unsigned>(f), mirror);
    const MeasureResult rp = tape.measure(V + h * D, items), rm = tape.measure(V - h * D, items);
    for (std::size_t k = 0; k < items.size(); ++k) {
      const std::string& id = tape.items()[static_cast<std::size_t>(items[k])].id;
      // The values are those of measure().
      EXPECT_EQ(r0.results[k].value, plain.results[k].value) << id;
      if (r0.results[k].status != ItemStatus::Ok) continue;
      if (!g[k].available || g[k].approximate) {
        if (none && f == 0) none->push_back(id + " (" + g[k].why + ")");
        continue;
      }
      out.push_back({id, directional(g[k].d, D), (rp.results[k].value - rm.results[k].value) / (2 * h)});
    }
  }
  return out;
}

// |analytic - numeric| within `rel` of the larger of |numeric| and `floor` (the size of a
// derivative that counts as zero: changes of the field's size, 1 mm, move a body item by ~1 mm).
void expect_close(const std::vector<Check>& checks, double rel, double floor, int allowed_misses = 0) {
  int misses = 0;
  for (const auto& c : checks) {
    const double err = std::abs(c.analytic - c.numeric);
    if (err > rel * std::max(std::abs(c.numeric), floor)) {
      ++misses;
      ADD_FAILURE_AT(__FILE__, __LINE__) << c.id << ": analytic " << c.analytic << ", central differences "
                                         << c.numeric;
    }
  }
  EXPECT_LE(misses, allowed_misses);
}

struct TemplateGradients : testing::Test {
  static const mnk::body::Template& t() {
    static const mnk::body::Template tt = mnk::body::load_template(mnk::test::shared_dir());
    return tt;
  }
};

TEST_F(TemplateGradients, StandardTapeMatchesCentralDifferences) {
  const Tape tape(t().mesh.F, t().mesh.V.rows(), t().landmarks);
  std::vector<std::string> none;
  const auto checks = check_all(tape, t().mesh.V, 3, 0.02, &none, &t().mirror);
  for (const auto& c : checks) std::printf("%-32s %12.6f %12.6f\n", c.id.c_str(), c.analytic, c.numeric);
  for (const auto& n : none) std::printf("no analytic derivative: %s\n", n.c_str());
  EXPECT_GE(checks.size(), 3u * 21u);
  expect_close(checks, 0.02, 0.05);
}

// The posed items' derivative goes back through the posing with the bone rotations held
// (pose/pose_derivative.h): exact for a poser that holds them, which this one does (each posture's
// rotations on the template).
TEST_F(TemplateGradients, ProtocolTapeMatchesCentralDifferencesWithTheRotationsHeld) {
  const auto rig = mnk::skeleton::load_body_rig(mnk::test::shared_dir());
  const Tape tape = mnk::body::protocol_tape(t(), rig, {}, mnk::body::protocol_poser_with_rotations_of(rig, t().mesh.V));
  std::vector<std::string> none;
  const auto checks = check_all(tape, t().mesh.V, 3, 0.02, &none, &t().mirror);
  for (const auto& c : checks) std::printf("%-32s %12.6f %12.6f\n", c.id.c_str(), c.analytic, c.numeric);
  for (const auto& n : none) std::printf("no analytic derivative: %s\n", n.c_str());
  // Every ANSUR II item but the three surface paths on a jump (docs/adjustment.md) has one.
  EXPECT_GE(checks.size(), 3u * 90u);
  EXPECT_LE(none.size(), 3u);
  expect_close(checks, 0.02, 0.05);
}

// With the rig's own poser the rotations follow the body (an aim turns a bone onto a direction
// from its joints, and the bones below it turn and move with it): the derivative takes that part
// too (pose_derivative.h), so every item agrees as closely as with the rotations held.
TEST_F(TemplateGradients, ProtocolTapeWithTheRigsPoserAgreesWithCentralDifferences) {
  const auto rig = mnk::skeleton::load_body_rig(mnk::test::shared_dir());
  const Tape tape = mnk::body::protocol_tape(t(), rig);
  const auto checks = check_all(tape, t().mesh.V, 3, 0.02, nullptr, &t().mirror);
  for (const auto& c : checks) std::printf("%-32s %12.6f %12.6f\n", c.id.c_str(), c.analytic, c.numeric);
  EXPECT_GE(checks.size(), 3u * 90u);
  expect_close(checks, 0.02, 0.05);
}

}  // namespace

namespace {

using namespace mnk::measure::item_builders;

ItemDef item(std::string id, Kind kind, Definition d) {
  ItemDef it;
  it.id = std::move(id);
  it.unit = "mm";
  d.kind = kind;
  it.def = std::move(d);
  return it;
}

// A capped elliptic cylinder with jittered vertices (slices cross slanted edges), bulged so
// that its girth has one maximum near mid height. The inner rows' heights are jittered too:
// the largest girth of a polyhedron lies at a vertex's level, and a flat ring of vertices
// would tie there.
mnk::TriMesh bulged_cylinder(int n_around, int n_rows) {
  mnk::TriMesh m = mnk::test::elliptic_cylinder(120, 80, n_around, n_rows, 600, true, 0.3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-3, 3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    if (m.V(v, 1) > 1 && m.V(v, 1) < 599) m.V(v, 1) += jitter(rng);
    const double s = 1 + 0.3 * std::sin(M_PI * m.V(v, 1) / 600);
    m.V(v, 0) *= s, m.V(v, 2) *= s;
  }
  return m;
}

// On the bulged cylinder: a girth, a searched girth, a surface path, a breadth, a height, a
// distance and the volume, against central differences along smooth fields and against the
// exact derivative of a uniform scaling (a length scales with the factor, the volume with its
// cube). The planes lie between vertex rows: a plane through a vertex is a kink of the girth.
// The height is checked by the scaling only: its floor is the minimum of the flat bottom's
// vertices, which has no derivative along fields that move them apart.
TEST(PrimitiveGradients, CylinderItemsMatchDifferencesAndScaling) {
  const mnk::TriMesh m = bulged_cylinder(48, 30);
  std::vector<Landmark> L{mnk::test::landmark_near(m, "mid", {120, 300, 0}),
                          mnk::test::landmark_near(m, "front", {0, 250, 80}),
                          mnk::test::landmark_near(m, "side", {-120, 420, 0}),
                          mnk::test::landmark_near(m, "top", {0, 590, 80})};
  std::vector<ItemDef> items;
  items.push_back(item("girth", Kind::Girth, horizontal_girth("mid", 7)));
  items.push_back(item("searched", Kind::Girth, searched_girth("mid", Search::Max, B("mid", -80), B("mid", 80))));
  items.push_back(item("path", Kind::SurfacePath, path({"mid", "front", "side"})));
  {
    Definition d;
    d.axis = Axis::X;
    d.region.lo[1] = B("mid", -50);
    d.region.hi[1] = B("mid", 50);
    items.push_back(item("breadth", Kind::Breadth, d));
  }
  items.push_back(item("height", Kind::Height, height("top")));
  items.push_back(item("distance", Kind::Distance, distance("mid", "side")));
  items.push_back(item("volume", Kind::Volume, Definition{}));
  const Tape tape(m.F, m.V.rows(), LandmarkSet(L), items);
  std::vector<std::string> none;
  const auto checks = check_all(tape, m.V, 4, 0.01, &none);
  for (const auto& n : none) ADD_FAILURE() << "no analytic derivative: " << n;
  EXPECT_EQ(checks.size(), 4u * items.size());
  std::vector<Check> mm, litres;
  for (const auto& c : checks)
    if (c.id != "height") (c.id == "volume" ? litres : mm).push_back(c);
  expect_close(mm, 0.01, 0.05);
  expect_close(litres, 0.01, 1e-4);

  // Uniform scaling about the floor centre: d value = value (lengths), 3 value (volume).
  std::vector<int> all(items.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<ItemGradient> g;
  const auto r = tape.measure_with_gradients(m.V, all, g);
  for (std::size_t k = 0; k < items.size(); ++k) {
    ASSERT_TRUE(g[k].available) << items[k].id << ": " << g[k].why;
    // The girths' planes and ranges lie at fixed offsets (mm) from their landmarks, which a
    // scaling does not scale: their values are not homogeneous.
    if (items[k].def.kind == Kind::Girth) continue;
    const double expected = (items[k].id == "volume" ? 3.0 : 1.0) * r.results[k].value;
    EXPECT_NEAR(directional(g[k].d, m.V), expected, 1e-6 * std::abs(expected)) << items[k].id;
  }
}

// A posed tape's gradient carried back through per-vertex skinning matrices: the derivative of
// the value measured on M [V; 1] with respect to V.
TEST(PrimitiveGradients, PullBackThroughSkinningMatrices) {
  const mnk::TriMesh m = bulged_cylinder(32, 12);
  std::vector<Landmark> L{mnk::test::landmark_near(m, "mid", {120, 300, 0})};
  const Tape tape(m.F, m.V.rows(), LandmarkSet(L), {item("girth", Kind::Girth, horizontal_girth("mid", 7))});
  // A smooth, vertex-varying linear map (a twist and a shear growing with height).
  std::vector<Eigen::Matrix<double, 3, 4>> M(static_cast<std::size_t>(m.V.rows()));
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const double s = m.V(v, 1) / 600.0;
    Eigen::Matrix<double, 3, 4> A = Eigen::Matrix<double, 3, 4>::Zero();
    A.leftCols<3>() = Eigen::AngleAxisd(0.3 * s, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                      (Eigen::Matrix3d::Identity() + 0.2 * s * Eigen::Vector3d::UnitX() * Eigen::RowVector3d::UnitZ());
    A(0, 3) = 10 * s;
    M[static_cast<std::size_t>(v)] = A;
  }
  auto pose = [&](const MatrixX3d& V) {
    MatrixX3d P(V.rows(), 3);
    for (Eigen::Index v = 0; v < V.rows(); ++v)
      P.row(v) = (M[static_cast<std::size_t>(v)] * V.row(v).transpose().homogeneous()).transpose();
    return P;
  };
  std::vector<ItemGradient> g;
  tape.measure_with_gradients(pose(m.V), {0}, g);
  ASSERT_TRUE(g[0].available);
  g[0].d.pull_back(M);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const MatrixX3d D = smooth_field(m.V, seed);
    const double h = 0.01;
    const double fd = (tape.measure(pose(m.V + h * D), {0}).results[0].value -
                       tape.measure(pose(m.V - h * D), {0}).results[0].value) / (2 * h);
    EXPECT_NEAR(directional(g[0].d, D), fd, 0.01 * std::max(std::abs(fd), 0.05));
  }
}

}  // namespace
