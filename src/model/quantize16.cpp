#include "model/quantize16.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace mnk::model {

void quantize16(const float* in, std::size_t rows, std::size_t cols, Quant16Row* params,
                std::int16_t* codes) {
  for (std::size_t r = 0; r < rows; ++r) {
    const float* x = in + r * cols;
    float lo = std::numeric_limits<float>::infinity();
    float hi = -lo;
    for (std::size_t c = 0; c < cols; ++c) {
      if (!std::isfinite(x[c]))
        throw InvalidInputError("16-bit quantization: value at row " + std::to_string(r) + ", column " +
                                std::to_string(c) + " is not finite");
      lo = std::min(lo, x[c]);
      hi = std::max(hi, x[c]);
    }
    Quant16Row p;
    if (cols > 0) {
      p.offset = static_cast<float>(0.5 * (static_cast<double>(lo) + static_cast<double>(hi)));
      const double step = (static_cast<double>(hi) - static_cast<double>(lo)) / (2.0 * kQuant16Limit);
      p.step = static_cast<float>(step);
      // Never round the step down: a smaller step could push extreme codes past the limit.
      if (static_cast<double>(p.step) < step) p.step = std::nextafter(p.step, std::numeric_limits<float>::infinity());
    }
    params[r] = p;
    std::int16_t* q = codes + r * cols;
    for (std::size_t c = 0; c < cols; ++c) {
      if (p.step == 0.0f) {
        q[c] = 0;
        continue;
      }
      // Codes from the stored (float32) offset and step, so decode sees what encode assumed.
      const double t = (static_cast<double>(x[c]) - static_cast<double>(p.offset)) / static_cast<double>(p.step);
      const double rounded = std::nearbyint(t);
      q[c] = static_cast<std::int16_t>(std::clamp(rounded, -32767.0, 32767.0));
    }
  }
}

void dequantize16(const Quant16Row* params, const std::int16_t* codes, std::size_t rows,
                  std::size_t cols, float* out) noexcept {
  for (std::size_t r = 0; r < rows; ++r) {
    const float offset = params[r].offset;
    const float step = params[r].step;
    const std::int16_t* q = codes + r * cols;
    float* y = out + r * cols;
    for (std::size_t c = 0; c < cols; ++c) y[c] = offset + step * static_cast<float>(q[c]);
  }
}

double quant16_error_bound(const Quant16Row& row, float max_abs) noexcept {
  const double ulp = std::ldexp(1.0, std::ilogb(std::max(max_abs, std::numeric_limits<float>::min())) - 23);
  return 0.5 * static_cast<double>(row.step) + 2.0 * ulp;
}

}  // namespace mnk::model
