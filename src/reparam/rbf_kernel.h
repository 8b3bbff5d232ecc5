// The radial basis functions of thesis section 7.1, each with shape parameter sigma > 0.
#pragma once

#include <string>

namespace mnk::reparam {

// Values are pinned: they are the C API's MNK_RBF_* codes.
enum class RbfKernel {
  Gaussian = 0,             // exp(-r^2 / sigma^2)
  Multiquadric = 1,         // sqrt(r^2 + sigma^2)
  InverseMultiquadric = 2,  // 1 / sqrt(r^2 + sigma^2)
  InverseQuadratic = 3,     // 1 / (r^2 + sigma^2)
  ThinPlate = 4,            // (r / sigma)^2 log(r / sigma), 0 at r = 0
  Polyharmonic3 = 5         // (r / sigma)^3
};
constexpr int kKernelCount = 6;

double rbf_value(RbfKernel kernel, double r, double sigma);

// "gaussian", "multiquadric", "inverse_multiquadric", "inverse_quadratic", "thin_plate",
// "polyharmonic3".
const char* kernel_name(RbfKernel kernel);

// InvalidInputError unless 0 <= code < kKernelCount.
RbfKernel kernel_from_int(int code);

}  // namespace mnk::reparam
