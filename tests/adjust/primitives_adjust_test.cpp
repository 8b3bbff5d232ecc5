// The adjustment on a shape with a known answer: a capped cylinder's girth onto a value while
// its height is kept, and the deformation basis' own properties.
#include <gtest/gtest.h>

#include <cmath>

#include "adjust/adjuster.h"
#include "core/error.h"
#include "measure/shapes.h"
#include "measure/tape.h"

namespace {

using namespace mnk::adjust;
using namespace mnk::measure;

struct Cylinder {
  mnk::TriMesh mesh;
  std::shared_ptr<const Adjuster> adjuster;
};

const Cylinder& cylinder() {
  static const Cylinder c = [] {
    Cylinder x;
    // r = 100 mm, 300 mm tall, capped, jittered (no exact mirror map: the asymmetric space).
    x.mesh = mnk::test::elliptic_cylinder(100, 100, 64, 24, 300, true, 0.2);
    LandmarkSet L({mnk::test::landmark_near(x.mesh, "mid", {100, 150, 0}),
                   mnk::test::landmark_near(x.mesh, "top", {100, 300, 0})});
    ItemDef girth;
    girth.id = "girth";
    girth.unit = "mm";
    girth.iso_class = IsoClass::LargeGirth;
    girth.def.kind = Kind::Girth;
    girth.def.points = {PointRef{{"mid"}}};
    ItemDef height;
    height.id = "height";
    height.unit = "mm";
    height.iso_class = IsoClass::Height;
    height.def.kind = Kind::Height;
    height.def.points = {PointRef{{"top"}}};
    auto tape = std::make_shared<const Tape>(x.mesh.F, x.mesh.V.rows(), L, std::vector<ItemDef>{girth, height});
    BasisOptions bo;
    bo.symmetric = false;
    bo.eigenfunctions = 30;
    auto basis = std::make_shared<const DeformationBasis>(x.mesh, std::vector<int32_t>{}, bo);
    x.adjuster = std::make_shared<const Adjuster>(std::make_shared<const TapeMeasurer>(tape, x.mesh.V.rows()), basis,
                                                  x.mesh);
    return x;
  }();
  return c;
}

TEST(CylinderAdjust, GirthGoesOntoItsValueAndTheHeightStays) {
  const auto& c = cylinder();
  for (double want : {2 * M_PI * 120, 2 * M_PI * 85}) {
    AdjustRequest req;
    ItemRequest r;
    r.id = "girth";
    r.value = want;
    req.items.push_back(r);
    const AdjustResult res = c.adjuster->adjust(c.mesh.V, req);
    EXPECT_TRUE(res.reached) << (res.problems.empty() ? "" : res.problems[0]);
    EXPECT_NEAR(res.items[0].after, want, 0.25 * 9);
    EXPECT_NEAR(res.items[1].after, res.items[1].before, 0.25 * 4);
    EXPECT_EQ(res.intersections_introduced, 0);
    // The girth plane's ring moved outward (inward) by about the radius change.
    const double r_mid = std::hypot(res.V(12 * 64, 0), res.V(12 * 64, 2));
    EXPECT_NEAR(r_mid, want / (2 * M_PI), 3.0);
  }
}

// A target the tape cannot take on the input body (its landmark's face collapsed to a point) is
// an error, unless the request leaves such items free: then the other targets are still met and
// the freed item's report says why.
TEST(CylinderAdjust, AnUnmeasurableTargetIsAnErrorOrLeftFree) {
  const auto& c = cylinder();
  mnk::MatrixX3d V = c.mesh.V;
  const int32_t f = mnk::test::landmark_near(c.mesh, "mid", {100, 150, 0}).face;
  for (int k = 1; k < 3; ++k) V.row(c.mesh.F(f, k)) = V.row(c.mesh.F(f, 0));
  AdjustRequest req;
  req.items = {{"girth", ItemMode::Target, 2 * M_PI * 110}, {"height", ItemMode::Target, 310}};
  EXPECT_THROW(c.adjuster->adjust(V, req), mnk::MeshError);
  req.free_unmeasurable = true;
  const AdjustResult res = c.adjuster->adjust(V, req);
  EXPECT_EQ(res.items[0].mode, ItemMode::Free);
  EXPECT_NE(res.items[0].note.find("cannot take it on the input body"), std::string::npos) << res.items[0].note;
  EXPECT_TRUE(res.items[1].reached) << (res.problems.empty() ? "" : res.problems[0]);
  EXPECT_NEAR(res.items[1].after, 310, 0.25 * 4);
}

TEST(CylinderAdjust, FreeHeightMayMoveAndSoftTargetsPullPartway) {
  const auto& c = cylinder();
  AdjustRequest req;
  req.unnamed = ItemMode::Free;
  ItemRequest r;
  r.id = "girth";
  r.value = 2 * M_PI * 110;
  r.weight = 0.2;  // soft: residual costs (0.2 r / tol)^2, against the energy of the change
  req.items.push_back(r);
  const AdjustResult res = c.adjuster->adjust(c.mesh.V, req);
  EXPECT_TRUE(res.reached);  // soft targets never count as misses
  EXPECT_GT(res.items[0].after, res.items[0].before + 1.0);
  EXPECT_EQ(res.items[1].mode, ItemMode::Free);
}

TEST(DeformationBasis, ModesAreOrderedBySmoothnessAndTheEnergyIsDiagonal) {
  const auto& b = cylinder().adjuster->basis();
  ASSERT_EQ(b.mode_count(), 90);  // 30 eigenfunctions x 3 axes
  for (int a = 0; a < 3; ++a)
    for (Eigen::Index j = b.first_mode(a) + 1; j < b.first_mode(a + 1); ++j)
      EXPECT_GE(b.weights()[j], b.weights()[j - 1]);
  EXPECT_DOUBLE_EQ(b.weights()[0], 1.0);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(b.mode_count());
  c[3] = 2.0;
  EXPECT_DOUBLE_EQ(b.energy(c), 4.0 * b.weights()[3]);
  // A unit coefficient moves the vertices by 1 mm root-mean-square.
  const mnk::MatrixX3d D = b.displacement(c);
  EXPECT_NEAR(std::sqrt(D.squaredNorm() / static_cast<double>(D.rows())), 2.0, 1e-9);
}

}  // namespace
