// SharedMatrix: a const Eigen::Map over values it owns (shared by its copies) or over bytes an
// owner keeps alive (a model file's). Lifetime, alignment, copy/move re-seating, and that it
// passes as an Eigen::Ref without a copy.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "manifold/dense_types.h"
#include "core/shared_matrix.h"

namespace {

using mnk::IndexMatrix;
using mnk::RowMatrix;
using mnk::SharedMatrix;

RowMatrix pattern(Eigen::Index rows, Eigen::Index cols) {
  RowMatrix m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = 0.5 * static_cast<double>(i) - 3.25 * static_cast<double>(j) + 1e-3;
  return m;
}

const double* data_of(const Eigen::Ref<const RowMatrix>& r) { return r.data(); }

TEST(SharedMatrix, OwnedValuesAreSharedByCopiesAndOutliveTheOriginal) {
  const RowMatrix values = pattern(4, 3);
  SharedMatrix<RowMatrix> a = values;
  EXPECT_TRUE(a == values);
  EXPECT_NE(a.data(), values.data());  // a copy of the values, owned
  SharedMatrix<RowMatrix> b = a;
  EXPECT_EQ(b.data(), a.data());  // copies share
  const double* at = a.data();
  a = SharedMatrix<RowMatrix>();  // re-seated to empty; b keeps the values
  EXPECT_EQ(a.rows(), 0);
  EXPECT_EQ(a.size(), 0);
  EXPECT_EQ(b.data(), at);
  EXPECT_TRUE(b == values);
  // From any expression, layouts converted.
  const Eigen::MatrixXd column_major = values;
  const SharedMatrix<RowMatrix> c = column_major.topRows(2);
  EXPECT_TRUE(c == values.topRows(2));
}

TEST(SharedMatrix, AViewKeepsItsOwnerAliveAndReleasesItWithTheLastCopy) {
  auto bytes = std::make_shared<std::vector<double>>(12);
  for (std::size_t i = 0; i < bytes->size(); ++i) (*bytes)[i] = static_cast<double>(i) * 1.5;
  const std::weak_ptr<std::vector<double>> watch = bytes;
  const double* p = bytes->data();
  SharedMatrix<RowMatrix> view = SharedMatrix<RowMatrix>::view(p, 3, 4, bytes);
  bytes.reset();
  ASSERT_FALSE(watch.expired());
  EXPECT_EQ(view.data(), p);  // in place, not copied
  EXPECT_EQ(view(2, 1), 9 * 1.5);
  SharedMatrix<RowMatrix> moved = std::move(view);
  EXPECT_EQ(view.size(), 0);  // NOLINT(bugprone-use-after-move): moved-from is empty
  EXPECT_EQ(view.owner(), nullptr);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(moved.data(), p);
  {
    const SharedMatrix<RowMatrix> copy = moved;
    moved = SharedMatrix<RowMatrix>(pattern(2, 2));  // re-seat: the copy still holds the bytes
    EXPECT_FALSE(watch.expired());
    EXPECT_EQ(copy(0, 3), 3 * 1.5);
  }
  EXPECT_TRUE(watch.expired());
  EXPECT_TRUE(moved == pattern(2, 2));
}

TEST(SharedMatrix, ViewsNeedOnlyTheScalarsAlignmentAndRefuseLess) {
  // Doubles 8 bytes past a 16-byte boundary: Eigen's default map is Unaligned, so products and
  // reductions over it give the values of an aligned copy.
  alignas(64) static double storage[1 + 6 * 5];
  for (int i = 0; i < 1 + 6 * 5; ++i) storage[i] = 1.0 / (1.0 + i);
  const double* odd = storage + 1;
  ASSERT_NE(reinterpret_cast<std::uintptr_t>(odd) % 16, 0u);
  const auto v = SharedMatrix<RowMatrix>::view(odd, 6, 5, nullptr);
  const RowMatrix copy = v;
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(5, -1.0, 2.0);
  EXPECT_TRUE((v * x).eval() == (copy * x).eval());
  EXPECT_EQ(v.squaredNorm(), copy.squaredNorm());
  // Less than a double's alignment is undefined behaviour for a map: refused.
  const auto* misaligned = reinterpret_cast<const double*>(reinterpret_cast<const unsigned char*>(storage) + 4);
  EXPECT_THROW(SharedMatrix<RowMatrix>::view(misaligned, 2, 2, nullptr), std::invalid_argument);
  EXPECT_THROW(SharedMatrix<RowMatrix>::view(nullptr, 2, 2, nullptr), std::invalid_argument);
  EXPECT_EQ(SharedMatrix<RowMatrix>::view(nullptr, 0, 2, nullptr).size(), 0);
}

TEST(SharedMatrix, PassesAsAnEigenRefWithoutACopy) {
  const SharedMatrix<RowMatrix> a = pattern(5, 2);
  EXPECT_EQ(data_of(a), a.data());
  IndexMatrix nb(2, 3);
  nb << 0, 1, 2, 1, 0, 2;
  const SharedMatrix<IndexMatrix> n = nb;
  EXPECT_EQ(n(1, 2), 2);
  EXPECT_TRUE(n.row(1) == nb.row(1));
}

}  // namespace
