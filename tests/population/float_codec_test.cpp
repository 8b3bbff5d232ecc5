#include "population/float_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/error.h"

namespace mnk::population {
namespace {

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * 4) == 0;
}

TEST(FloatCodec, RoundTripsBitPatternsExactly) {
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0, 5);
  std::vector<float> ref(30000), v(30000);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ref[i] = n(rng);
    v[i] = ref[i] + 0.01f * n(rng);
  }
  // Special values survive too: signed zero, infinities, NaN payloads, denormals.
  v[0] = -0.0f;
  v[1] = std::numeric_limits<float>::infinity();
  v[2] = std::numeric_limits<float>::denorm_min();
  uint32_t nan_bits = 0x7fc01234u;
  std::memcpy(&v[3], &nan_bits, 4);
  const std::string with_ref = encode_floats(v.data(), v.size(), ref.data());
  EXPECT_TRUE(same_bits(decode_floats(with_ref, v.size(), ref.data()), v));
  const std::string no_ref = encode_floats(v.data(), v.size(), nullptr);
  EXPECT_TRUE(same_bits(decode_floats(no_ref, v.size(), nullptr), v));
  // Close to its reference, the data compress well below the 4 bytes per value they take raw.
  EXPECT_LT(with_ref.size(), 0.75 * 4 * v.size());
}

TEST(FloatCodec, DamagedBytesAreCorruptErrors) {
  const std::vector<float> v(100, 1.5f);
  std::string b = encode_floats(v.data(), v.size(), nullptr);
  EXPECT_THROW(decode_floats(b, 101, nullptr), CorruptError);
  EXPECT_THROW(decode_floats(b.substr(0, b.size() / 2), 100, nullptr), CorruptError);
  b[b.size() / 2] ^= 0x55;
  EXPECT_THROW(decode_floats(b, 100, nullptr), CorruptError);
}

}  // namespace
}  // namespace mnk::population
