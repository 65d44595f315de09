// nn::tanh_f32 against double precision: its error in units in the last place over floats of every binade (a
// sample of every 61st bit pattern in the suite; every float with IMIN_TANH_EVERY_FLOAT=1, about a minute), its
// symmetry, and its special values.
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

// The largest error over the non-negative finite floats with bit patterns 0, stride, 2 stride, ...; also checks
// that tanh_f32(-x) is -tanh_f32(x) bit for bit at each of them.
double worst_error(std::uint32_t stride, float* where, std::uint64_t* asymmetric) {
  double worst = 0.0;
  for (std::uint64_t b = 0; b < 0x7f800000u; b += stride) {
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

TEST(TanhF32, IsWithinOnePointZeroFourUlpOfDoublePrecision) {
  const char* every = std::getenv("IMIN_TANH_EVERY_FLOAT");
  const std::uint32_t stride = every != nullptr && every[0] == '1' ? 1 : 61;
  float where = 0.0f;
  std::uint64_t asymmetric = 0;
  const double worst = worst_error(stride, &where, &asymmetric);
  std::printf("tanh_f32: worst error %.4f ulp at %a (every %u-th float)\n", worst, static_cast<double>(where),
              stride);
  EXPECT_LE(worst, 1.04) << "at " << where;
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
  // Monotone across the switch between the polynomial and the exponential form.
  float previous = nn::tanh_f32(0.7f);
  for (float x = 0.7f; x < 0.8f; x = std::nextafter(x, 1.0f)) {
    const float y = nn::tanh_f32(x);
    ASSERT_GE(y, previous) << x;
    previous = y;
  }
}

TEST(TanhF32, IsTheFloat32ActivationOfTanh) {
  for (float x = -12.0f; x <= 12.0f; x += 0.01f) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(nn::activate(nn::Activation::tanh, x)),
              std::bit_cast<std::uint32_t>(nn::tanh_f32(x)));
  }
}

}  // namespace
