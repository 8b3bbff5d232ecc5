#include "model/float16.h"

#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"

namespace mnk::model {

namespace {
inline std::uint32_t bits_of(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  return u;
}
inline float float_of(std::uint32_t u) {
  float x;
  std::memcpy(&x, &u, 4);
  return x;
}
// Drops the low `shift` bits of m, rounding to nearest with ties to even.
inline std::uint32_t shift_round_even(std::uint32_t m, unsigned shift) {
  const std::uint32_t q = m >> shift;
  const std::uint32_t rem = m & ((1u << shift) - 1u);
  const std::uint32_t half = 1u << (shift - 1u);
  return (rem > half || (rem == half && (q & 1u))) ? q + 1u : q;
}
}  // namespace

std::uint16_t float_to_half(float x) noexcept {
  const std::uint32_t u = bits_of(x);
  const auto sign = static_cast<std::uint16_t>((u >> 16) & 0x8000u);
  const std::uint32_t a = u & 0x7FFFFFFFu;
  if (a > 0x7F800000u) return static_cast<std::uint16_t>(sign | 0x7E00u);  // NaN (quiet)
  if (a >= 0x477FF000u) return static_cast<std::uint16_t>(sign | 0x7C00u);  // rounds to >= 65536
  if (a >= 0x38800000u) {
    // Normal half: rebias the exponent from 127 to 15 and round the mantissa from 23 to 10 bits;
    // a carry out of the mantissa correctly increments the exponent.
    const std::uint32_t rebased = a - (112u << 23);
    return static_cast<std::uint16_t>(sign | shift_round_even(rebased, 13));
  }
  // Subnormal half (units of 2^-24) or zero. a = m * 2^(e - 150) with the implicit bit in m.
  const std::uint32_t e = a >> 23;
  if (e < 102) return sign;  // below 2^-25: rounds to zero (2^-25 itself ties to even zero)
  const std::uint32_t m = (a & 0x7FFFFFu) | 0x800000u;
  return static_cast<std::uint16_t>(sign | shift_round_even(m, 126u - e));
}

float half_to_float(std::uint16_t h) noexcept {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  const std::uint32_t exp = (h >> 10) & 0x1Fu;
  const std::uint32_t man = h & 0x3FFu;
  if (exp == 0x1F) return float_of(sign | 0x7F800000u | (man << 13));  // inf, NaN
  if (exp != 0) return float_of(sign | ((exp + 112u) << 23) | (man << 13));
  // Zero or subnormal: man * 2^-24, exact in float.
  const float v = static_cast<float>(man) * 0x1p-24f;
  return sign ? -v : v;
}

void encode_float16_array(const float* in, std::size_t n, std::uint16_t* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const float x = in[i];
    if (!std::isfinite(x))
      throw InvalidInputError("float16 encoding: value " + std::to_string(i) + " is not finite");
    const std::uint16_t h = float_to_half(x);
    if ((h & 0x7C00u) == 0x7C00u)
      throw RangeError("float16 encoding: value " + std::to_string(i) + " = " + std::to_string(x) +
                       " exceeds the float16 range (|x| <= 65504); scale the data or store float32");
    out[i] = h;
  }
}

void decode_float16_array(const std::uint16_t* in, std::size_t n, float* out) noexcept {
  // Branch-free so that the loop vectorizes (a model's basis has millions of values): the
  // magnitude bits shifted into a float's place are the value times 2^-112, exactly, for
  // normal and subnormal halves alike; multiplying by 2^112 is exact. Infinity and NaN (half
  // exponent 31) come out >= 2^16 and get the all-ones exponent instead.
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t h = in[i];
    const float scaled = float_of((h & 0x7FFFu) << 13) * 0x1p112f;
    std::uint32_t u = bits_of(scaled);
    u = scaled >= 65536.0f ? (u | 0x7F800000u) : u;
    out[i] = float_of(u | ((h & 0x8000u) << 16));
  }
}

}  // namespace mnk::model
