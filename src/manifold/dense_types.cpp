#include "manifold/dense_types.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk {

void require_finite(const Eigen::Ref<const RowMatrix>& A, const char* what) {
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j)
      if (!std::isfinite(A(i, j)))
        throw InvalidInputError(std::string(what) + " row " + std::to_string(i) + ", column " +
                                std::to_string(j) + " is not finite (" + std::to_string(A(i, j)) + ")");
}

}  // namespace mnk
