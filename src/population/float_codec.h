// Lossless compression of float32 arrays that lie close to a reference array (a fitted body
// next to the neutral body): the bit pattern of each value minus that of its reference value
// (mod 2^32), zigzag-coded so that small differences of either sign have small codes, split
// into four byte planes (the high planes are then nearly all zero), then zlib (deflate).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace mnk::population {

// reference: n values, or nullptr to predict each value by the one before it.
std::string encode_floats(const float* values, std::size_t n, const float* reference);

// Inverse of encode_floats; CorruptError when the bytes do not decode to exactly n values.
std::vector<float> decode_floats(std::string_view bytes, std::size_t n, const float* reference);

}  // namespace mnk::population
