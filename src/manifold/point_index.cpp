#include "manifold/point_index.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/retryable_once.h"

namespace mnk::manifold {

// A named namespace, not an anonymous one: PointIndex::Impl (declared in the header) holds these
// types, and a class with external linkage should not hold types without it (-Wsubobject-linkage).
namespace point_index_detail {

// nanoflann's dataset interface over a row-major matrix.
struct RowsAdaptor {
  const SharedMatrix<RowMatrix>* P = nullptr;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(P->rows()); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*P)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d)); }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, RowsAdaptor>,
                                                 RowsAdaptor, -1, uint32_t>;

}  // namespace point_index_detail

using point_index_detail::RowsAdaptor;
using point_index_detail::Tree;

struct PointIndex::Impl {
  SharedMatrix<RowMatrix> points;
  RowsAdaptor adaptor;
  // Built by the first query, not by the constructor: a model holds four indices, and opening
  // it should not build trees a synthesis may never search (issue 20). The tree is the same
  // whenever it is built.
  RetryableOnce<Tree> tree;

  const Tree& get() {
    return tree.get([&] {
      return std::make_unique<Tree>(static_cast<int>(points.cols()), adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    });
  }
};

PointIndex::PointIndex() = default;
PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

PointIndex::PointIndex(SharedMatrix<RowMatrix> P) : impl_(std::make_unique<Impl>()) {
  if (P.rows() < 1 || P.cols() < 1) throw InvalidInputError("a point index needs at least one point of dimension >= 1");
  require_finite(P, "point");
  impl_->points = std::move(P);
  impl_->adaptor.P = &impl_->points;
}

std::vector<int> PointIndex::nearest(const double* q, int count) const {
  if (!impl_) throw InvalidInputError("the point index is empty");
  const Eigen::Index d = impl_->points.cols();
  for (Eigen::Index j = 0; j < d; ++j)
    if (!std::isfinite(q[j])) throw InvalidInputError("query component " + std::to_string(j) + " is not finite");
  const auto n = static_cast<size_t>(std::max(1, std::min<int>(count, static_cast<int>(impl_->points.rows()))));
  std::vector<uint32_t> idx(n);
  std::vector<double> dist(n);
  const size_t found = impl_->get().knnSearch(q, n, idx.data(), dist.data());
  // The tree breaks ties arbitrarily; order equal distances by index for reproducible results.
  std::vector<std::pair<double, int>> hits(found);
  for (size_t a = 0; a < found; ++a) hits[a] = {dist[a], static_cast<int>(idx[a])};
  std::sort(hits.begin(), hits.end());
  std::vector<int> out(found);
  for (size_t a = 0; a < found; ++a) out[a] = hits[a].second;
  return out;
}

int PointIndex::nearest(const double* q) const { return nearest(q, 1).front(); }

Eigen::Index PointIndex::size() const { return impl_ ? impl_->points.rows() : 0; }
Eigen::Index PointIndex::dimension() const { return impl_ ? impl_->points.cols() : 0; }
const SharedMatrix<RowMatrix>& PointIndex::points() const {
  if (!impl_) throw InvalidInputError("the point index is empty");
  return impl_->points;
}

}  // namespace mnk::manifold
