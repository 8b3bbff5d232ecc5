#include "scan/point_tree.h"

#include <nanoflann.hpp>

#include <cmath>

#include "core/error.h"

namespace mnk::scan {

namespace {

struct RowsAdaptor {
  const MatrixX3d* P = nullptr;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(P->rows()); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*P)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d)); }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, RowsAdaptor>, RowsAdaptor, 3,
                                                 uint32_t>;

}  // namespace

struct PointTree::Impl {
  MatrixX3d points;
  RowsAdaptor adaptor;
  std::unique_ptr<Tree> tree;
};

PointTree::PointTree(const MatrixX3d& P) : impl_(std::make_unique<Impl>()) {
  if (P.rows() < 1) throw InvalidInputError("a point tree needs at least one point");
  if (!P.allFinite()) throw InvalidInputError("a point tree needs finite points");
  impl_->points = P;
  impl_->adaptor.P = &impl_->points;
  impl_->tree = std::make_unique<Tree>(3, impl_->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
}

PointTree::~PointTree() = default;
PointTree::PointTree(PointTree&&) noexcept = default;
PointTree& PointTree::operator=(PointTree&&) noexcept = default;

int PointTree::nearest(const Eigen::Vector3d& q, double* squared_distance) const {
  uint32_t i = 0;
  double d2 = 0;
  impl_->tree->knnSearch(q.data(), 1, &i, &d2);
  if (squared_distance) *squared_distance = d2;
  return static_cast<int>(i);
}

int PointTree::nearest(const Eigen::Vector3d& q, int k, int* idx, double* d2) const {
  uint32_t buf[64];
  const size_t n = static_cast<size_t>(std::min<int>(std::min(k, 64), static_cast<int>(impl_->points.rows())));
  const size_t found = impl_->tree->knnSearch(q.data(), n, buf, d2);
  for (size_t a = 0; a < found; ++a) idx[a] = static_cast<int>(buf[a]);
  return static_cast<int>(found);
}

const MatrixX3d& PointTree::points() const { return impl_->points; }

}  // namespace mnk::scan
