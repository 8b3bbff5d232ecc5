#include "reparam/rbf_kernel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace mnk::reparam {
namespace {

TEST(RbfKernel, ValuesFollowTheThesisDefinitions) {
  const double r = 1.5, s = 2.0;
  EXPECT_DOUBLE_EQ(rbf_value(RbfKernel::Gaussian, r, s), std::exp(-2.25 / 4.0));
  EXPECT_DOUBLE_EQ(rbf_value(RbfKernel::Multiquadric, r, s), std::sqrt(6.25));
  EXPECT_DOUBLE_EQ(rbf_value(RbfKernel::InverseMultiquadric, r, s), 1.0 / std::sqrt(6.25));
  EXPECT_DOUBLE_EQ(rbf_value(RbfKernel::InverseQuadratic, r, s), 1.0 / 6.25);
  EXPECT_DOUBLE_EQ(rbf_value(RbfKernel::ThinPlate, r, s), 0.5625 * std::log(0.75));
  EXPECT_DOUBLE_EQ(rbf_value(RbfKernel::Polyharmonic3, r, s), 0.421875);
  EXPECT_EQ(rbf_value(RbfKernel::ThinPlate, 0.0, s), 0.0);
}

TEST(RbfKernel, NamesAndCodes) {
  EXPECT_STREQ(kernel_name(kernel_from_int(4)), "thin_plate");
  EXPECT_THROW(kernel_from_int(6), InvalidInputError);
  EXPECT_THROW(kernel_from_int(-1), InvalidInputError);
}

}  // namespace
}  // namespace mnk::reparam
