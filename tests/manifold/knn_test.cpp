#include "manifold/knn.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "support/synthetic_manifolds.h"

namespace mnk::manifold {
namespace {

// Reference: full sort of directly computed distances.
IndexMatrix knn_reference(const RowMatrix& X, int k) {
  IndexMatrix out(X.rows(), k);
  std::vector<int> order(static_cast<std::size_t>(X.rows()));
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return (X.row(i) - X.row(a)).squaredNorm() < (X.row(i) - X.row(b)).squaredNorm();
    });
    for (int j = 0; j < k; ++j) out(i, j) = order[static_cast<std::size_t>(j)];
  }
  return out;
}

TEST(Knn, MatchesDirectSortInHighDimension) {
  test::Rng rng(7);
  RowMatrix X(300, 100);
  for (Eigen::Index i = 0; i < X.size(); ++i) X.data()[i] = 1e3 + rng.normal();  // large offset: cancellation
  const IndexMatrix got = knn_exact(X, 10);
  EXPECT_EQ(got, knn_reference(X, 10));
  for (Eigen::Index i = 0; i < X.rows(); ++i) EXPECT_EQ(got(i, 0), i);
}

TEST(Knn, SeparatesNearTiesThatTheGramTrickBlurs) {
  // Neighbours 1 and 2 of sample 0 differ in squared distance by 2e-9, while the far sample 3
  // keeps the norms near 1e6 even after centring: the Gram trick alone cannot order them.
  RowMatrix X(4, 2);
  X << 1e6, 0, 1e6 + 1.0, 0, 1e6, -1.0 - 1e-9, -1e6, 0;
  const IndexMatrix got = knn_exact(X, 3);
  EXPECT_EQ(got(0, 1), 1);
  EXPECT_EQ(got(0, 2), 2);
}

TEST(Knn, RejectsDuplicatesNaNAndBadK) {
  RowMatrix X = RowMatrix::Random(20, 5);
  X.row(13) = X.row(4);
  try {
    knn_exact(X, 4);
    FAIL() << "duplicates accepted";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("samples 4 and 13 are identical"), std::string::npos) << e.what();
  }
  X.row(13).setRandom();
  X(7, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(knn_exact(X, 4), InvalidInputError);
  X(7, 2) = 0.5;
  EXPECT_THROW(knn_exact(X, 0), InvalidInputError);
  EXPECT_THROW(knn_exact(X, 21), InvalidInputError);
  EXPECT_NO_THROW(knn_exact(X, 20));
}

}  // namespace
}  // namespace mnk::manifold
