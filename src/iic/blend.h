// Blending of IIC coordinate sets (thesis 4.3.1): lengths linearly, angles on the circle.
//
// Weights must be finite and sum to 1 (within 1e-9); negative weights extrapolate. For each
// angle the chart is centred at the weighted circular mean ref = atan2(sum w sin a, sum w cos a),
// a symmetric function of the inputs, and the result is ref + sum w wrap(a - ref), wrapped
// back into theta's [-pi, pi) and phi's [0, 2pi). Because the reference does not single out an
// input, the result does not depend on the inputs' order (the thesis's "choose one angle as
// reference" would). When the weighted unit vectors cancel (|sum w e^{ia}| < 1e-12) the mean is
// undefined and the chart is centred at 0.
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
