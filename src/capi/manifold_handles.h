// The opaque C handles of the manifold and reparameterization APIs (internal).
#pragma once

#include "manifold/shape_manifold.h"
#include "reparam/kernel_sweep.h"

struct mnk_manifold {
  mnk::manifold::ShapeManifold manifold;
};

struct mnk_reparam {
  mnk::reparam::PiecewiseRbf map;
  mnk::reparam::SweepResult sweep;  // empty unless the kernel was chosen automatically
};

namespace mnk::capi {

// A caller's row-major rows x cols array as a matrix (copied). InvalidInputError for NULL data,
// zero sizes, or sizes beyond int.
RowMatrix rows_of(const double* data, size_t rows, size_t cols, const char* name);

}  // namespace mnk::capi
