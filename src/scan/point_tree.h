// Nearest points of a fixed 3-D point set (a scan, a template's vertices) through a k-d tree
// (nanoflann), behind a pimpl so that no nanoflann type leaks out. The general d-dimensional
// index of src/manifold allocates per query; registration asks millions of 3-D queries.
#pragma once

#include <memory>

#include "mesh/tri_mesh.h"

namespace mnk::scan {

class PointTree {
 public:
  // P: N >= 1 finite points (copied). InvalidInputError otherwise.
  explicit PointTree(const MatrixX3d& P);
  ~PointTree();
  PointTree(PointTree&&) noexcept;
  PointTree& operator=(PointTree&&) noexcept;

  // Index of the point nearest to q and its squared distance.
  int nearest(const Eigen::Vector3d& q, double* squared_distance = nullptr) const;
  // Up to k nearest points (ascending distance) into idx/d2 (each holding k); returns the count.
  int nearest(const Eigen::Vector3d& q, int k, int* idx, double* d2) const;

  const MatrixX3d& points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mnk::scan
