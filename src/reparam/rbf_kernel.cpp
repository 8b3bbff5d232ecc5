#include "reparam/rbf_kernel.h"

#include <cmath>

#include "core/error.h"

namespace mnk::reparam {

double rbf_value(RbfKernel kernel, double r, double sigma) {
  switch (kernel) {
    case RbfKernel::Gaussian: return std::exp(-(r * r) / (sigma * sigma));
    case RbfKernel::Multiquadric: return std::sqrt(r * r + sigma * sigma);
    case RbfKernel::InverseMultiquadric: return 1.0 / std::sqrt(r * r + sigma * sigma);
    case RbfKernel::InverseQuadratic: return 1.0 / (r * r + sigma * sigma);
    case RbfKernel::ThinPlate: {
      if (r == 0.0) return 0.0;
      const double q = r / sigma;
      return q * q * std::log(q);
    }
    case RbfKernel::Polyharmonic3: {
      const double q = r / sigma;
      return q * q * q;
    }
  }
  throw InvalidInputError("unknown RBF kernel " + std::to_string(static_cast<int>(kernel)));
}

const char* kernel_name(RbfKernel kernel) {
  switch (kernel) {
    case RbfKernel::Gaussian: return "gaussian";
    case RbfKernel::Multiquadric: return "multiquadric";
    case RbfKernel::InverseMultiquadric: return "inverse_multiquadric";
    case RbfKernel::InverseQuadratic: return "inverse_quadratic";
    case RbfKernel::ThinPlate: return "thin_plate";
    case RbfKernel::Polyharmonic3: return "polyharmonic3";
  }
  return "unknown";
}

RbfKernel kernel_from_int(int code) {
  if (code < 0 || code >= kKernelCount)
    throw InvalidInputError("RBF kernel code " + std::to_string(code) + " is not in [0, " + std::to_string(kKernelCount) + ")");
  return static_cast<RbfKernel>(code);
}

}  // namespace mnk::reparam
