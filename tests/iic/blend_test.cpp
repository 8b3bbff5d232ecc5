// Blending: commutative, order-independent, angles on the circle, checked weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "iic/blend.h"
#include "iic/geometry.h"
#include "support/makehuman_bodies.h"

namespace mnk::test {
namespace {

struct Bodies {
  Topology topo;
  std::vector<iic::Coordinates> x;
  Bodies() : topo(makehuman_base_body().F, makehuman_base_body().V.rows()) {
    for (const MatrixX3d& V : makehuman_bodies(4)) x.push_back(iic::encode(topo, V));
  }
};
const Bodies& bodies() {
  static const Bodies b;
  return b;
}

// Largest difference, angles compared on the circle.
double distance(const iic::Coordinates& a, const iic::Coordinates& b) {
  double m = (a.col(0) - b.col(0)).cwiseAbs().maxCoeff();
  for (Eigen::Index e = 0; e < a.rows(); ++e)
    for (int c = 1; c < 3; ++c) m = std::max(m, std::abs(iic::wrap_pi(a(e, c) - b(e, c))));
  return m;
}

TEST(IicBlend, TwoWayIsCommutative) {
  const auto& b = bodies();
  for (double t : {0.0, 0.3, 0.5, 0.9, 1.25}) {
    const iic::Coordinates ab = iic::blend({&b.x[0], &b.x[1]}, {1 - t, t});
    const iic::Coordinates ba = iic::blend({&b.x[1], &b.x[0]}, {t, 1 - t});
    EXPECT_LE(distance(ab, ba), 1e-12) << "t = " << t;
  }
  // The end points are the inputs.
  EXPECT_LE(distance(iic::blend({&b.x[0], &b.x[1]}, {1.0, 0.0}), b.x[0]), 1e-12);
}

TEST(IicBlend, NWayDoesNotDependOnOrder) {
  const auto& b = bodies();
  std::vector<int> order = {0, 1, 2, 3};
  const std::vector<double> w = {0.4, 0.3, 0.2, 0.1};
  auto run = [&](const std::vector<int>& o) {
    std::vector<const iic::Coordinates*> s;
    std::vector<double> ww;
    for (int k : o) {
      s.push_back(&b.x[static_cast<std::size_t>(k)]);
      ww.push_back(w[static_cast<std::size_t>(k)]);
    }
    return iic::blend(s, ww);
  };
  const iic::Coordinates ref = run(order);
  while (std::next_permutation(order.begin(), order.end())) EXPECT_LE(distance(run(order), ref), 1e-12);
}

TEST(IicBlend, AnglesWrapAroundPlusMinusPi) {
  // theta: -pi + 0.1 and pi - 0.1 are 0.2 apart through pi; their mean is -pi (= pi), not 0.
  EXPECT_NEAR(std::abs(iic::wrap_pi(iic::blend_angle(-M_PI + 0.1, M_PI - 0.1, 0.5))), M_PI, 1e-12);
  EXPECT_NEAR(iic::blend_angle(-M_PI + 0.1, M_PI - 0.1, 0.25), -M_PI + 0.05, 1e-12);
  // phi: 0.1 and 2 pi - 0.3 blend to -0.1 (= 2 pi - 0.1).
  iic::Coordinates a(1, 3), c(1, 3);
  a << 1.0, M_PI - 0.1, 0.1;
  c << 3.0, -M_PI + 0.1, 2 * M_PI - 0.3;
  const iic::Coordinates m = iic::blend({&a, &c}, {0.5, 0.5});
  EXPECT_NEAR(m(0, 0), 2.0, 1e-15);
  EXPECT_NEAR(m(0, 1), -M_PI, 1e-12);  // theta in [-pi, pi)
  EXPECT_NEAR(m(0, 2), 2 * M_PI - 0.1, 1e-12);
  // Three angles around pi, in any order.
  EXPECT_NEAR(iic::wrap_pi(iic::blend_angle(M_PI - 0.2, -M_PI + 0.2, 0.75) - (-M_PI + 0.1)), 0.0, 1e-12);
}

TEST(IicBlend, FloatStorageMatchesDouble) {
  const auto& b = bodies();
  const iic::CoordinatesF f0 = b.x[0].cast<float>(), f1 = b.x[1].cast<float>();
  const iic::Coordinates d = iic::blend({&b.x[0], &b.x[1]}, {0.3, 0.7});
  const iic::Coordinates f = iic::blend_f32({&f0, &f1}, {0.3, 0.7});
  EXPECT_LE(distance(d, f), 1e-5);
}

TEST(IicBlend, BadWeightsAndInputs) {
  const auto& b = bodies();
  EXPECT_THROW(iic::blend({&b.x[0], &b.x[1]}, {0.5, 0.6}), InvalidInputError);
  EXPECT_THROW(iic::blend({&b.x[0], &b.x[1]}, {std::nan(""), 1.0}), InvalidInputError);
  EXPECT_THROW(iic::blend({&b.x[0]}, {0.5, 0.5}), InvalidInputError);
  EXPECT_THROW(iic::blend(std::vector<const iic::Coordinates*>{}, {}), InvalidInputError);
  const iic::Coordinates shorter = b.x[1].topRows(10);
  EXPECT_THROW(iic::blend({&b.x[0], &shorter}, {0.5, 0.5}), InvalidInputError);
  iic::Coordinates nan = b.x[1];
  nan(5, 2) = std::nan("");
  EXPECT_THROW(iic::blend({&b.x[0], &nan}, {0.5, 0.5}), InvalidInputError);
  // Extrapolating far enough drives some length to <= 0.
  iic::Coordinates a(1, 3), c(1, 3);
  a << 1.0, 0.0, 0.0;
  c << 3.0, 0.0, 0.0;
  EXPECT_NO_THROW(iic::blend({&a, &c}, {1.2, -0.2}));
  EXPECT_THROW(iic::blend({&a, &c}, {1.6, -0.6}), RangeError);
}

}  // namespace
}  // namespace mnk::test
