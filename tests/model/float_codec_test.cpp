// float16 and row-quantized int16: exactness where promised and the documented error bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/error.h"
#include "model/float16.h"
#include "model/quantize16.h"

namespace {

using namespace mnk::model;

TEST(Float16, EveryHalfSurvivesARoundTrip) {
  for (std::uint32_t h = 0; h < 65536; ++h) {
    const auto half = static_cast<std::uint16_t>(h);
    const float f = half_to_float(half);
    if (std::isnan(f)) {
      EXPECT_TRUE(std::isnan(half_to_float(float_to_half(f)))) << h;
      continue;
    }
    EXPECT_EQ(float_to_half(f), half) << "half 0x" << std::hex << h;
  }
}

// The array decoder (branch-free) gives the same bits as the scalar one for every half.
TEST(Float16, ArrayDecodeEqualsScalarDecodeForEveryHalf) {
  std::vector<std::uint16_t> all(65536);
  for (std::uint32_t h = 0; h < 65536; ++h) all[h] = static_cast<std::uint16_t>(h);
  std::vector<float> out(all.size());
  decode_float16_array(all.data(), all.size(), out.data());
  for (std::uint32_t h = 0; h < 65536; ++h) {
    const float a = out[h], b = half_to_float(static_cast<std::uint16_t>(h));
    std::uint32_t ua, ub;
    std::memcpy(&ua, &a, 4);
    std::memcpy(&ub, &b, 4);
    ASSERT_EQ(ua, ub) << "half 0x" << std::hex << h;
  }
}

TEST(Float16, KnownValues) {
  EXPECT_EQ(float_to_half(1.0f), 0x3C00);
  EXPECT_EQ(float_to_half(-2.0f), 0xC000);
  EXPECT_EQ(float_to_half(65504.0f), 0x7BFF);
  EXPECT_EQ(float_to_half(0x1p-24f), 0x0001);  // smallest subnormal
  EXPECT_EQ(float_to_half(0x1p-25f), 0x0000);  // halfway to zero: ties to even
  EXPECT_EQ(float_to_half(0x1.8p-25f), 0x0001);
  EXPECT_EQ(float_to_half(65520.0f), 0x7C00);  // halfway to 65536: rounds to infinity
  EXPECT_EQ(float_to_half(1.0f + 0x1p-11f), 0x3C00);  // tie, even mantissa stays
  EXPECT_EQ(float_to_half(1.0f + 0x3p-11f), 0x3C02);  // tie, odd mantissa rounds up
  EXPECT_FLOAT_EQ(half_to_float(0x3555), 0.333251953125f);
}

TEST(Float16, NearestAndWithinTheDocumentedBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> exponent(-30.0f, 15.9f);
  std::bernoulli_distribution negative(0.5);
  for (int i = 0; i < 200000; ++i) {
    float x = std::exp2(exponent(rng));
    if (negative(rng)) x = -x;
    const std::uint16_t h = float_to_half(x);
    const double err = std::abs(static_cast<double>(half_to_float(h)) - x);
    if (std::abs(x) >= 0x1p-14f)
      ASSERT_LE(err, std::ldexp(std::abs(static_cast<double>(x)), -11)) << x;
    else
      ASSERT_LE(err, 0x1p-25) << x;
    // No neighbouring half is closer.
    for (int d : {-1, 1}) {
      const auto nb = static_cast<std::uint16_t>(h + d);
      const float y = half_to_float(nb);
      if ((nb & 0x7FFF) >= 0x7C00 || (h & 0x7FFF) == 0 || std::signbit(y) != std::signbit(x)) continue;
      ASSERT_GE(std::abs(static_cast<double>(y) - x), err) << x;
    }
  }
}

TEST(Float16, ArrayEncodingRefusesWhatDoesNotFit) {
  std::uint16_t out[3];
  const float ok[3] = {0.5f, -65504.0f, 1e-9f};
  EXPECT_NO_THROW(encode_float16_array(ok, 3, out));
  const float big[2] = {1.0f, 70000.0f};
  EXPECT_THROW(encode_float16_array(big, 2, out), mnk::RangeError);
  const float nan[1] = {std::numeric_limits<float>::quiet_NaN()};
  EXPECT_THROW(encode_float16_array(nan, 1, out), mnk::InvalidInputError);
}

TEST(Quant16, ErrorStaysWithinTheBound) {
  // Rows like sample deltas: different offsets and spreads, including a wide magnitude.
  std::mt19937 rng(11);
  const std::size_t rows = 40, cols = 3000;
  std::vector<float> x(rows * cols);
  for (std::size_t r = 0; r < rows; ++r) {
    std::normal_distribution<float> dist(static_cast<float>(r) - 20.0f, std::pow(10.0f, static_cast<float>(r % 7) - 4.0f));
    for (std::size_t c = 0; c < cols; ++c) x[r * cols + c] = dist(rng);
  }
  std::vector<Quant16Row> params(rows);
  std::vector<std::int16_t> codes(rows * cols);
  quantize16(x.data(), rows, cols, params.data(), codes.data());
  std::vector<float> y(rows * cols);
  dequantize16(params.data(), codes.data(), rows, cols, y.data());
  for (std::size_t r = 0; r < rows; ++r) {
    float lo = x[r * cols], hi = lo, max_abs = 0;
    for (std::size_t c = 0; c < cols; ++c) {
      lo = std::min(lo, x[r * cols + c]);
      hi = std::max(hi, x[r * cols + c]);
      max_abs = std::max(max_abs, std::abs(x[r * cols + c]));
    }
    EXPECT_GE(params[r].step, (hi - lo) / 65532.0f);
    EXPECT_LE(params[r].step, (hi - lo) / 65532.0f * 1.0001f);
    const double bound = quant16_error_bound(params[r], max_abs);
    double worst = 0;
    for (std::size_t c = 0; c < cols; ++c) {
      worst = std::max(worst, std::abs(static_cast<double>(y[r * cols + c]) - x[r * cols + c]));
      ASSERT_LE(std::abs(codes[r * cols + c]), kQuant16Limit + 1);
    }
    EXPECT_LE(worst, bound) << "row " << r;
    // The bound is tight: where the step is well above the float32 spacing of the values, the
    // worst error comes close to half a step. (Rows whose spread is tiny against their magnitude
    // sit on a float grid coarser than the step and come back exactly.)
    if (params[r].step > 8.0f * std::ldexp(1.0f, std::ilogb(max_abs) - 23)) {
      EXPECT_GE(worst, 0.4 * params[r].step) << "row " << r;
    }
  }
}

TEST(Quant16, ConstantRowsAreExactAndNonFiniteIsRefused) {
  const float x[6] = {3.25f, 3.25f, 3.25f, -1.0f, 0.0f, 1.0f};
  Quant16Row p[2];
  std::int16_t q[6];
  quantize16(x, 2, 3, p, q);
  EXPECT_EQ(p[0].step, 0.0f);
  float y[6];
  dequantize16(p, q, 2, 3, y);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(y[i], 3.25f);
  EXPECT_NEAR(y[3], -1.0f, quant16_error_bound(p[1], 1.0f));
  EXPECT_NEAR(y[4], 0.0f, quant16_error_bound(p[1], 1.0f));
  EXPECT_NEAR(y[5], 1.0f, quant16_error_bound(p[1], 1.0f));
  const float bad[2] = {1.0f, std::numeric_limits<float>::infinity()};
  EXPECT_THROW(quantize16(bad, 1, 2, p, q), mnk::InvalidInputError);
}

}  // namespace
