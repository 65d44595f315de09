// nn::tanh_f32 against double precision: its error in units in the last place (in the suite: every float from 2^-13
// to the clamp, where the rational form does its work, and every 61st bit pattern elsewhere; every float with
// IMIN_TANH_EVERY_FLOAT=1, about a minute), its symmetry, its special values, and how far it is from monotone.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "nn/activation.hpp"

namespace {

// |got - exact| in units of the float spacing at the float nearest to `exact` (the smaller spacing, at a power of
// two, so the measure never flatters).
double ulp_error(float got, double exact) {
  const float nearest = static_cast<float>(exact);
  if (nearest == 0.0f) return got == 0.0f ? 0.0 : std::numeric_limits<double>::infinity();
  const double up = static_cast<double>(std::nextafter(std::fabs(nearest), std::numeric_limits<float>::infinity())) -
                    std::fabs(nearest);
  const double down = static_cast<double>(std::fabs(nearest)) -
                      std::nextafter(std::fabs(nearest), 0.0f);
  return std::fabs(static_cast<double>(got) - exact) / std::fmin(up, down);
}

// Where the suite takes every float: [2^-13, 9.02] (below, P and Q round to 1 and tanh(x) is x; above, it is 1).
constexpr std::uint32_t kDenseFrom = 0x39000000u;  // 2^-13
constexpr std::uint32_t kDenseTo = 0x41105000u;    // 9.02

// The largest error over the non-negative finite floats with bit patterns 0, stride, 2 stride, ..., and every one
// in [kDenseFrom, kDenseTo]; also checks that tanh_f32(-x) is -tanh_f32(x) bit for bit at each of them.
double worst_error(std::uint32_t stride, float* where, std::uint64_t* asymmetric) {
  double worst = 0.0;
  for (std::uint64_t b = 0; b < 0x7f800000u; b += (b >= kDenseFrom && b < kDenseTo) ? 1 : stride) {
    const float x = std::bit_cast<float>(static_cast<std::uint32_t>(b));
    const float got = nn::tanh_f32(x);
    const double error = ulp_error(got, std::tanh(static_cast<double>(x)));
    if (error > worst) {
      worst = error;
      *where = x;
    }
    if (std::bit_cast<std::uint32_t>(nn::tanh_f32(-x)) != (std::bit_cast<std::uint32_t>(got) | 0x80000000u)) {
      ++*asymmetric;
    }
  }
  return worst;
}

TEST(TanhF32, IsWithinSixPointTwoFourUlpOfDoublePrecision) {
  const char* every = std::getenv("IMIN_TANH_EVERY_FLOAT");
  const std::uint32_t stride = every != nullptr && every[0] == '1' ? 1 : 61;
  float where = 0.0f;
  std::uint64_t asymmetric = 0;
  const double worst = worst_error(stride, &where, &asymmetric);
  std::printf("tanh_f32: worst error %.4f ulp at %a (every float of [2^-13, 9.02], every %u-th elsewhere)\n", worst, static_cast<double>(where),
              stride);
  EXPECT_LE(worst, 6.24) << "at " << where;
  EXPECT_EQ(asymmetric, 0u);
}

TEST(TanhF32, KeepsSignedZerosTinyValuesInfinitiesAndNaN) {
  EXPECT_EQ(std::bit_cast<std::uint32_t>(nn::tanh_f32(0.0f)), 0u);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(nn::tanh_f32(-0.0f)), 0x80000000u);
  const float tiny = std::numeric_limits<float>::denorm_min();
  EXPECT_EQ(nn::tanh_f32(tiny), tiny);
  EXPECT_EQ(nn::tanh_f32(-1e-20f), -1e-20f);
  EXPECT_EQ(nn::tanh_f32(std::numeric_limits<float>::infinity()), 1.0f);
  EXPECT_EQ(nn::tanh_f32(-std::numeric_limits<float>::infinity()), -1.0f);
  EXPECT_EQ(nn::tanh_f32(9.5f), 1.0f);
  EXPECT_EQ(nn::tanh_f32(-1e30f), -1.0f);
  EXPECT_TRUE(std::isnan(nn::tanh_f32(std::numeric_limits<float>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(nn::tanh_f32(-std::numeric_limits<float>::quiet_NaN())));
  // Never above 1 (the quotient is clamped: unclamped, rounding puts it one unit above near x = 8).
  for (float x = 7.0f; x < 9.5f; x = std::nextafter(x, 10.0f)) ASSERT_LE(nn::tanh_f32(x), 1.0f) << x;
}

// A quotient of two rounded polynomials is monotone only within its rounding (the exponential form of before
// 2026-12-24 had no drop here): over every float of [2^-13, 9.02], a step to the next float goes down by at most
// 8 units of the result.
TEST(TanhF32, IsMonotoneWithinItsRounding) {
  float previous = 0.0f;
  double worst_drop = 0.0;
  std::uint64_t drops = 0;
  for (std::uint32_t b = kDenseFrom; b <= kDenseTo; ++b) {
    const float y = nn::tanh_f32(std::bit_cast<float>(b));
    if (y < previous) {
      ++drops;
      worst_drop = std::fmax(worst_drop, static_cast<double>(previous - y) / (std::nextafter(y, 2.0f) - y));
    }
    previous = y;
  }
  std::printf("tanh_f32: %llu drops, the largest %.0f units\n", static_cast<unsigned long long>(drops), worst_drop);
  EXPECT_LE(worst_drop, 8.0);
}

TEST(TanhF32, IsTheFloat32ActivationOfTanh) {
  for (float x = -12.0f; x <= 12.0f; x += 0.01f) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(nn::activate(nn::Activation::tanh, x)),
              std::bit_cast<std::uint32_t>(nn::tanh_f32(x)));
  }
}

}  // namespace
