// Row-wise 16-bit quantization: each row of a matrix is stored as int16 codes with its own float32
// offset and step, x ≈ offset + step * q. Meant for deltas against a mean (sample IIC minus the
// population mean) and for basis vectors, whose rows span a narrow range each.
//
// Error bound: every decoded value is within step/2 of the input plus the float32 rounding of
// the decode itself, where step = (row max - row min) / 65532 (rounded up to float32); a constant
// row decodes exactly.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mnk::model {

// Largest code magnitude; the step is chosen so codes stay within ±32766 with a margin for the
// float32 rounding of offset and step.
inline constexpr std::int32_t kQuant16Limit = 32766;

struct Quant16Row {
  float offset = 0.0f;
  float step = 0.0f;  // 0 for a constant row
};

// Quantizes rows x cols row-major values; `params` gets `rows` entries, `codes` rows * cols.
// Throws InvalidInputError (naming row and column) for a non-finite value.
void quantize16(const float* in, std::size_t rows, std::size_t cols, Quant16Row* params,
                std::int16_t* codes);

void dequantize16(const Quant16Row* params, const std::int16_t* codes, std::size_t rows,
                  std::size_t cols, float* out) noexcept;

// The bound quantize16 guarantees for a row, given its parameters and the largest magnitude in
// the row: step/2 plus two float32 ulps of that magnitude for the decode arithmetic.
double quant16_error_bound(const Quant16Row& row, float max_abs) noexcept;

}  // namespace mnk::model
