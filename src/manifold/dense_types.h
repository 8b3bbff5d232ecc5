// Row-major dense matrices used for sample sets: one sample (or neighbour list) per row, as the
// C API hands them over.
#pragma once

#include <Eigen/Core>

namespace mnk {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using IndexMatrix = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Throws InvalidInputError naming the first non-finite entry of `what` (row, column).
void require_finite(const Eigen::Ref<const RowMatrix>& A, const char* what);

}  // namespace mnk
