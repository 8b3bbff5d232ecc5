#include "spectrum/ritz_merge.h"

#include <gtest/gtest.h>

namespace mnk::spectrum {
namespace {

RitzSet run_of(std::vector<double> values, double shift, int first_vector_id = 0) {
  RitzSet r;
  r.values = std::move(values);
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    r.reach.push_back(std::abs(r.values[i] - shift));
    r.vectors.push_back(Eigen::VectorXd::Constant(1, first_vector_id + static_cast<double>(i)));
  }
  return r;
}

// The figures of the failure this rule fixes (icosphere(3) Laplace-Beltrami, slice size 11,
// bottom window 70/32 of a slice): lambda_1 = 0 from the bottom run at shift -2.1e-6 came out
// 3.2e-14, from a repair run centred at 11.84 8.0e-11; `floor` was 2.1e-4, so an absolute
// comparison (1e-7 floor = 2.1e-11) counted two zeros and the slice saw 26 values below a
// shift of inertia 25.
TEST(RitzMerge, AValueFarFromItsShiftMatchesRelativeToItsReach) {
  const double floor = 2.09e-4;
  EXPECT_TRUE(same_cluster(3.2e-14, 2.1e-6, 8.0e-11, 11.84, floor));
  const RitzSet bottom = run_of({3.2e-14, 1.99999917688693, 1.99999917688696}, -2.1e-6);
  const RitzSet repair = run_of({8.0e-11, 1.99999917688694, 1.99999917688697}, 11.84, 10);
  const RitzSet merged = merge_runs(bottom, repair, floor, /*with_vectors=*/true);
  ASSERT_EQ(merged.values.size(), 3u);
  // Ties go to the run whose shift lies nearer: the bottom run, for all three values.
  EXPECT_EQ(merged.values[0], 3.2e-14);
  EXPECT_EQ(merged.vectors[0][0], 0.0);
  EXPECT_EQ(merged.vectors[2][0], 2.0);
}

TEST(RitzMerge, NearZeroValuesSeenCloseToTheirShiftStayDistinct) {
  // Both found 1e-6 from their shift: the absolute floor decides, and 1e-9 apart is two values.
  EXPECT_FALSE(same_cluster(0.0, 1e-6, 1e-9, 1e-6, 1e-4));
  const RitzSet merged = merge_runs(run_of({0.0}, 0.0), run_of({1e-9}, 0.0), 1e-4, false);
  EXPECT_EQ(merged.values.size(), 2u);
}

TEST(RitzMerge, RelativeDistanceDecidesAwayFromZero) {
  EXPECT_TRUE(same_cluster(10.0, 1.0, 10.0 + 5e-7, 1.0, 1e-4));
  EXPECT_FALSE(same_cluster(10.0, 1.0, 10.0 + 2e-6, 1.0, 1e-4));
}

TEST(RitzMerge, EachClusterComesWholeFromTheRunWithMoreCopies) {
  // A 5-fold multiplet at 19.48: the first run found 3 copies, the second all 5 but is farther.
  const RitzSet a = run_of({11.85, 19.48, 19.48 + 1e-13, 19.48 + 2e-13}, 19.0);
  const RitzSet b = run_of({19.48, 19.48, 19.48 + 1e-13, 19.48 + 1e-13, 19.48 + 2e-13, 28.67}, 24.0, 10);
  const RitzSet m = merge_runs(a, b, 1e-4, true);
  ASSERT_EQ(m.values.size(), 7u);
  EXPECT_EQ(m.vectors[0][0], 0.0);  // 11.85 from a
  for (int i = 1; i <= 5; ++i) EXPECT_EQ(m.vectors[static_cast<std::size_t>(i)][0], 10.0 + (i - 1)) << i;
  EXPECT_EQ(m.vectors[6][0], 15.0);  // 28.67 from b
  EXPECT_DOUBLE_EQ(m.reach[1], 24.0 - 19.48);
}

}  // namespace
}  // namespace mnk::spectrum
