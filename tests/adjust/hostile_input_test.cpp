// Bad requests get a precise error naming what is wrong; conflicting or infeasible targets get
// a report (which items, how far), not a wrong body.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "adjust_fixture.h"
#include "core/error.h"

namespace {

using namespace mnk::adjust;
using mnk::test::adjust_fixture;

AdjustRequest one(const std::string& id, double value) {
  AdjustRequest req;
  ItemRequest r;
  r.id = id;
  r.value = value;
  req.items.push_back(r);
  return req;
}

template <class E>
void expect_error(const AdjustRequest& req, const std::string& fragment, const mnk::MatrixX3d* V = nullptr) {
  const auto& f = adjust_fixture();
  try {
    f.adjuster->adjust(V ? *V : f.tmpl.mesh.V, req);
    ADD_FAILURE() << "no error; expected one mentioning '" << fragment << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(AdjustHostile, NonFiniteTargetsAreRefusedNamingTheItem) {
  expect_error<mnk::InvalidInputError>(one("stature", std::numeric_limits<double>::quiet_NaN()), "stature");
  expect_error<mnk::InvalidInputError>(one("hip_circumference", INFINITY), "hip_circumference");
}

TEST(AdjustHostile, UnknownRepeatedAndUnmeasurableItems) {
  expect_error<mnk::NotFoundError>(one("waist_girth", 900), "waist_girth");
  AdjustRequest twice = one("stature", 1700);
  twice.items.push_back(twice.items[0]);
  expect_error<mnk::InvalidInputError>(twice, "twice");
  expect_error<mnk::InvalidInputError>(one("age", 30), "age");
  AdjustRequest neg = one("stature", 1700);
  neg.items[0].weight = -1;
  expect_error<mnk::InvalidInputError>(neg, "weight");
}

TEST(AdjustHostile, KnobsOutOfTheirBounds) {
  AdjustRequest r = one("stature", 1700);
  r.tolerance_fraction = 0;
  expect_error<mnk::InvalidInputError>(r, "tolerance_fraction");
  r = one("stature", 1700);
  r.max_iterations = 0;
  expect_error<mnk::InvalidInputError>(r, "max_iterations");
  r = one("stature", 1700);
  r.unnamed = ItemMode::Target;
  expect_error<mnk::InvalidInputError>(r, "not named");
}

TEST(AdjustHostile, WrongTopologyAndNonFiniteBodies) {
  const auto& f = adjust_fixture();
  const mnk::MatrixX3d small = f.tmpl.mesh.V.topRows(100);
  expect_error<mnk::TopologyError>(one("stature", 1700), "vertices", &small);
  mnk::MatrixX3d nan = f.tmpl.mesh.V;
  nan(5, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_error<mnk::InvalidInputError>(one("stature", 1700), "non-finite", &nan);
}

TEST(AdjustConflict, ContradictoryTargetsGiveAReportNotAWrongBody) {
  // Crotch height above the stature: no body has it. The report must name the misses and how
  // far, and say the result did not reach its targets.
  const auto& f = adjust_fixture();
  AdjustRequest req = one("stature", 1600);
  ItemRequest r;
  r.id = "crotch_height";
  r.value = 1650;
  req.items.push_back(r);
  const AdjustResult res = f.adjuster->adjust(f.tmpl.mesh.V, req);
  EXPECT_FALSE(res.reached);
  ASSERT_FALSE(res.problems.empty());
  bool named = false;
  for (const auto& p : res.problems) named = named || p.find("crotch_height") != std::string::npos ||
                                                p.find("stature") != std::string::npos;
  EXPECT_TRUE(named) << res.problems[0];
  for (const auto& p : res.problems) std::printf("problem: %s\n", p.c_str());
}

TEST(AdjustConflict, ATargetFarBeyondThePopulationIsInfeasibleAndSaysHowFar) {
  const auto& f = adjust_fixture();
  const AdjustResult res = f.adjuster->adjust(f.tmpl.mesh.V, one("waist_circumference", 2500));
  EXPECT_FALSE(res.reached);
  const int k = f.adjuster->measurer().find("waist_circumference");
  const ItemReport& ir = res.items[static_cast<std::size_t>(k)];
  EXPECT_FALSE(ir.reached);
  EXPECT_NE(ir.note.find("asked for 2500"), std::string::npos) << ir.note;
  EXPECT_NE(ir.note.find("got"), std::string::npos) << ir.note;
  std::printf("note: %s\n", ir.note.c_str());
}

}  // namespace
