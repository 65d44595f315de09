// elementary/exponential.hpp against long double references over wide sweeps: exp, log and log1p within 4 ulp,
// pow within its documented bound; the edge cases (0, infinities, NaN, overflow, underflow) as the C library gives
// them; and power() exact for powers of two.
#include "elementary/exponential.hpp"

#include <gtest/gtest.h>

#include <math.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace {

double ulps(double got, long double want) {
  const double w = static_cast<double>(want);
  if (got == w) return 0.0;
  const double spacing = std::nextafter(std::fabs(w), HUGE_VAL) - std::fabs(w);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - want) / spacing);
}

TEST(Exponential, ExpWithinFourUlp) {
  double worst = 0.0;
  for (double x = -744.0; x < 709.7; x += 0.0123457) worst = std::fmax(worst, ulps(elementary::exp(x), ::expl(x)));
  for (double x = -1e-3; x < 1e-3; x += 1.234e-6) worst = std::fmax(worst, ulps(elementary::exp(x), ::expl(x)));
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(elementary::exp(0.0), 1.0);
  EXPECT_EQ(elementary::exp(710.0), HUGE_VAL);
  EXPECT_EQ(elementary::exp(-746.0), 0.0);
  EXPECT_TRUE(std::isnan(elementary::exp(std::nan(""))));
  EXPECT_GT(elementary::exp(-740.0), 0.0) << "subnormal results are kept";
}

TEST(Exponential, LogAndLog1pWithinFourUlp) {
  double worst = 0.0;
  for (double x = 1e-300; x < 1e300; x *= 1.0137) worst = std::fmax(worst, ulps(elementary::log(x), ::logl(x)));
  for (double x = 0.5; x < 2.0; x += 1.37e-5) worst = std::fmax(worst, ulps(elementary::log(x), ::logl(x)));
  EXPECT_LE(worst, 4.0);
  worst = 0.0;
  for (double x = -0.999; x < 10.0; x += 1.37e-4) worst = std::fmax(worst, ulps(elementary::log1p(x), ::log1pl(x)));
  for (double x = 1e-300; x < 1e-3; x *= 1.05) {
    worst = std::fmax(worst, ulps(elementary::log1p(x), ::log1pl(x)));
    worst = std::fmax(worst, ulps(elementary::log1p(-x), ::log1pl(-x)));
  }
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(elementary::log(1.0), 0.0);
  EXPECT_EQ(elementary::log(0.0), -HUGE_VAL);
  EXPECT_EQ(elementary::log(HUGE_VAL), HUGE_VAL);
  EXPECT_TRUE(std::isnan(elementary::log(-1.0)));
  EXPECT_EQ(elementary::log1p(-1.0), -HUGE_VAL);
}

TEST(Exponential, PowerIsRepeatedSquaring) {
  EXPECT_EQ(elementary::power(2.0, 10), 1024.0);
  EXPECT_EQ(elementary::power(0.5, 0), 1.0);
  EXPECT_NEAR(elementary::power(0.999, 1000), std::pow(0.999, 1000), 1e-14);
}

// pow(x, y) = e^(y log x): its relative error, in units of 2^-52 after removing |y ln x| of them (what log's
// rounding carries into the exponent), over the ranges a driver's (v / v0)^delta sees and beyond.
TEST(Exponential, PowWithinItsDocumentedBound) {
  double worst = 0.0;
  for (double x = 1e-4; x < 20.0; x *= 1.00731) {
    for (double y = 0.25; y < 12.0; y += 0.0917) {
      const long double want = ::powl(static_cast<long double>(x), static_cast<long double>(y));
      const double relative =
          static_cast<double>(std::fabs(static_cast<long double>(elementary::pow(x, y)) - want) / want / 0x1p-52L);
      worst = std::fmax(worst, relative - std::fabs(y * std::log(x)));
    }
  }
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(elementary::pow(0.0, 2.5), 0.0);
  EXPECT_EQ(elementary::pow(0.0, 0.0), 1.0);
  EXPECT_EQ(elementary::pow(1.0, 1e300), 1.0);
  EXPECT_EQ(elementary::pow(7.0, 0.0), 1.0);
  EXPECT_EQ(elementary::pow(2.0, 10.0), 1024.0);
  EXPECT_TRUE(std::isnan(elementary::pow(-1.0, 2.0)));
  EXPECT_TRUE(std::isnan(elementary::pow(std::nan(""), 2.0)));
}

}  // namespace
