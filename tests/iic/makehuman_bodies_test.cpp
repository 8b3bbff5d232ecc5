// The shared test-support bodies: distinct, finite, human-sized, reproducible.
#include <gtest/gtest.h>

#include "support/makehuman_bodies.h"

namespace mnk::test {
namespace {

TEST(MakehumanBodies, DistinctPlausibleAndReproducible) {
  const TriMesh& base = makehuman_base_body();
  ASSERT_EQ(base.V.rows(), 13380);
  const auto bodies = makehuman_bodies(4);
  ASSERT_EQ(bodies.size(), 4u);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const MatrixX3d& V = bodies[i];
    ASSERT_EQ(V.rows(), base.V.rows());
    ASSERT_TRUE(V.allFinite());
    const double height = V.col(1).maxCoeff() - V.col(1).minCoeff();  // decimetres, Y up
    EXPECT_GT(height, 14.0) << "body " << i;
    EXPECT_LT(height, 20.0) << "body " << i;
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GT((V - bodies[j]).cwiseAbs().maxCoeff(), 0.05) << "bodies " << i << " and " << j;
  }
  EXPECT_EQ((makehuman_bodies(2)[1] - bodies[1]).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace mnk::test
