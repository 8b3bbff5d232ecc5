// Nearest-neighbour search in a low-dimensional point set (shape parameters, standardized body
// sizes) through a k-d tree (nanoflann), behind a pimpl so that no nanoflann type leaks out.
#pragma once

#include <memory>
#include <vector>

#include "manifold/dense_types.h"
#include "core/shared_matrix.h"

namespace mnk::manifold {

class PointIndex {
 public:
  PointIndex();
  // P  N by d points, N >= 1, d >= 1, finite: shared, not copied (a copy is made of anything
  // that is not a SharedMatrix already).
  explicit PointIndex(SharedMatrix<RowMatrix> P);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;

  // Index of the point nearest to q (d values); exact ties are broken arbitrarily.
  int nearest(const double* q) const;
  // Indices of the `count` nearest points, ascending distance, equal distances by index
  // (count clamped to N).
  std::vector<int> nearest(const double* q, int count) const;

  Eigen::Index size() const;
  Eigen::Index dimension() const;
  const SharedMatrix<RowMatrix>& points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mnk::manifold
