// nn::exp_f32 and nn::log1p_f32 against double precision: the error in units in the last place over every float
// of the ranges where the result is neither saturated nor trivially x or 1 (exp: |x| in [2^-25, 104]; log1p:
// x in (-1, -2^-25] and [2^-25, 2^40]), and every 61st bit pattern beyond; their special values. About 20 s in
// release; the sanitizer suite leaves them out (CExportF32 runs the same code under it, every 4093rd float).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "nn/activation.hpp"

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// |got - exact| in units of the float spacing at the float nearest to `exact`, the smaller spacing at a power of
// two; for a subnormal exact value, the subnormal spacing.
double ulp_error(float got, double exact) {
  const double spacing_floor = 0x1p-149;
  const float nearest = static_cast<float>(exact);
  if (std::isinf(nearest)) return std::isinf(got) && (got > 0) == (nearest > 0) ? 0.0 : kInf;
  const double a = std::fabs(static_cast<double>(nearest));
  const double up = static_cast<double>(std::nextafter(static_cast<float>(a), kInf)) - a;
  const double down = a - static_cast<double>(std::nextafter(static_cast<float>(a), 0.0f));
  const double spacing = std::fmax(spacing_floor, a == 0.0 ? up : std::fmin(up, down));
  return std::fabs(static_cast<double>(got) - exact) / spacing;
}

struct Worst {
  double error = 0.0;
  float at = 0.0f;
};

// The worst error of f against g over the floats of bit patterns [from, to] (one sign), every `stride`-th.
template <class F, class G>
void sweep(std::uint32_t from, std::uint32_t to, std::uint32_t stride, float sign, F f, G g, Worst* worst) {
  for (std::uint64_t b = from; b <= to; b += stride) {
    const float x = sign * std::bit_cast<float>(static_cast<std::uint32_t>(b));
    const double error = ulp_error(f(x), g(static_cast<double>(x)));
    if (error > worst->error) *worst = {error, x};
  }
}

constexpr std::uint32_t kTiny = 0x33000000u;  // 2^-25

TEST(ExpF32, IsWithinOnePointFiveUlpOverEveryFloat) {
  const auto f = [](float x) { return nn::exp_f32(x); };
  const auto g = [](double x) { return std::exp(x); };
  Worst worst;
  const std::uint32_t top = std::bit_cast<std::uint32_t>(104.0f);
  for (float sign : {1.0f, -1.0f}) {
    sweep(kTiny, top, 1, sign, f, g, &worst);         // every float of the working range
    sweep(0, kTiny, 61, sign, f, g, &worst);          // tiny: e^x rounds to 1 or its neighbour
    sweep(top, 0x7f7fffffu, 61, sign, f, g, &worst);  // saturated: 0 or +inf
  }
  std::printf("exp_f32: worst error %.4f ulp at %a\n", worst.error, static_cast<double>(worst.at));
  EXPECT_LE(worst.error, 1.5) << "at " << worst.at;  // measured over every float: 1.332 at 0x1.196af2p+6
}

TEST(Log1pF32, IsWithinTwoPointOneOneUlpOverEveryFloat) {
  const auto f = [](float x) { return nn::log1p_f32(x); };
  const auto g = [](double x) { return std::log1p(x); };
  Worst worst;
  const std::uint32_t big = std::bit_cast<std::uint32_t>(0x1p40f);
  const std::uint32_t minus_one = std::bit_cast<std::uint32_t>(1.0f);
  sweep(kTiny, big, 1, 1.0f, f, g, &worst);
  sweep(kTiny, minus_one - 1, 1, -1.0f, f, g, &worst);
  sweep(0, kTiny, 61, 1.0f, f, g, &worst);
  sweep(0, kTiny, 61, -1.0f, f, g, &worst);
  sweep(big, 0x7f7fffffu, 61, 1.0f, f, g, &worst);
  std::printf("log1p_f32: worst error %.4f ulp at %a\n", worst.error, static_cast<double>(worst.at));
  EXPECT_LE(worst.error, 2.11) << "at " << worst.at;  // measured over every float: 2.108 at 0x1.abeabcp-2
}

TEST(ExpLogF32, SpecialValues) {
  EXPECT_EQ(nn::exp_f32(0.0f), 1.0f);
  EXPECT_EQ(nn::exp_f32(-0.0f), 1.0f);
  EXPECT_EQ(nn::exp_f32(89.0f), kInf);
  EXPECT_EQ(nn::exp_f32(kInf), kInf);
  EXPECT_EQ(nn::exp_f32(-kInf), 0.0f);
  EXPECT_GT(nn::exp_f32(-100.0f), 0.0f) << "subnormal results are kept";
  EXPECT_TRUE(std::isnan(nn::exp_f32(std::nanf(""))));
  EXPECT_EQ(nn::log1p_f32(0.0f), 0.0f);
  EXPECT_TRUE(std::signbit(nn::log1p_f32(-0.0f)));
  EXPECT_EQ(nn::log1p_f32(-1.0f), -kInf);
  EXPECT_EQ(nn::log1p_f32(kInf), kInf);
  EXPECT_EQ(nn::log1p_f32(1e-30f), 1e-30f);
  EXPECT_TRUE(std::isnan(nn::log1p_f32(-1.5f)));
  EXPECT_TRUE(std::isnan(nn::log1p_f32(-kInf)));
  EXPECT_TRUE(std::isnan(nn::log1p_f32(std::nanf(""))));
}

}  // namespace
