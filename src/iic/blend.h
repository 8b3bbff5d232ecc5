// Blending of IIC coordinate sets (thesis 4.3.1): lengths linearly, angles on the circle.
//
// Weights must be finite and sum to 1 (within 1e-9); negative weights extrapolate. Angles use
// the thesis's scheme: subtract a reference angle, wrap the differences into [-pi, pi), blend
// them linearly, add the reference back, and wrap into theta's [-pi, pi) or phi's [0, 2pi).
// The thesis picks "one of the angles" as reference, which makes the result depend on the
// order of the inputs whenever they spread over more than half a circle; here the reference is
// the angle of the input with the largest weight (ties: the smallest angle), a choice that does
// not depend on the order, so blend(A, B, t) = blend(B, A, 1 - t) and any permutation of an
// n-way blend gives the same result. Inputs within half a circle of each other blend to the same
// value for any reference, so the result is continuous in the weights.
// A blended length <= 0 (far extrapolation) has no triangle to describe: RangeError naming the
// edge. Inputs may be stored in double or float.
#pragma once

#include <vector>

#include "iic/encode.h"

namespace mnk::iic {

using CoordinatesF = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;

Coordinates blend(const std::vector<const Coordinates*>& sets, const std::vector<double>& weights);
Coordinates blend_f32(const std::vector<const CoordinatesF*>& sets, const std::vector<double>& weights);

// Blends two angles (the primitive used above), exposed for tests: weights (1 - t, t).
double blend_angle(double a, double b, double t);

// InvalidInputError unless weights are finite, as many as sets, and sum to 1 within 1e-9.
void check_weights(const std::vector<double>& weights, std::size_t n_sets);

}  // namespace mnk::iic
