// IEEE 754 binary16 ("half") conversion, round to nearest, ties to even. Model files may store
// large arrays (sample bases) as float16 to halve their size; the relative error of a value in
// the normal range [2^-14, 65504] is at most 2^-11, the absolute error below it at most 2^-25.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mnk::model {

// Largest finite float16 value.
inline constexpr float kFloat16Max = 65504.0f;

// Nearest half of x. Values beyond ±65504 (after rounding) become ±infinity, NaN stays NaN;
// encode_float16_array refuses both, so only the checked form is used for model data.
std::uint16_t float_to_half(float x) noexcept;
float half_to_float(std::uint16_t h) noexcept;

// Encodes n values; throws InvalidInputError for a non-finite value and RangeError for one whose
// magnitude exceeds kFloat16Max, naming its index.
void encode_float16_array(const float* in, std::size_t n, std::uint16_t* out);
void decode_float16_array(const std::uint16_t* in, std::size_t n, float* out) noexcept;

}  // namespace mnk::model
