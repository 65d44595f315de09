// elementary/trigonometric.hpp against long double: cos(2 pi t) within 2e-16 absolute over a dense sweep of [0, 1)
// (Box-Muller's angles) and beyond for t >= 0, where the range reduction is exact; within 8e-16 for t < 0, where
// t - floor(t) rounds (2 pi 2^-53 = 7e-16); exact at the quarter turns, periodic, and even to that bound.
#include "elementary/trigonometric.hpp"

#include <gtest/gtest.h>

#include <math.h>

#include <cmath>

namespace {

constexpr long double kTwoPi = 6.283185307179586476925286766559005768L;

double error_at(double t) {
  return static_cast<double>(std::fabs(static_cast<long double>(elementary::cos_turns(t)) - ::cosl(kTwoPi * t)));
}

TEST(Trigonometric, CosTurnsWithinTwoTimesTenToTheMinusSixteen) {
  double worst = 0.0;
  for (double t = 0.0; t < 1.0; t += 1.0 / 3000017.0) worst = std::fmax(worst, error_at(t));
  for (double t = 1e-300; t < 1e-3; t *= 1.1) worst = std::fmax(worst, error_at(t));
  for (double t = 0.0; t < 7.5; t += 0.000731) worst = std::fmax(worst, error_at(t));
  EXPECT_LE(worst, 2e-16);
  double negative = 0.0;
  for (double t = -7.5; t < 0.0; t += 0.000731) negative = std::fmax(negative, error_at(t));
  EXPECT_LE(negative, 8e-16);
}

TEST(Trigonometric, CosTurnsIsExactAtQuarterTurnsPeriodicAndEven) {
  EXPECT_EQ(elementary::cos_turns(0.0), 1.0);
  EXPECT_EQ(elementary::cos_turns(0.25), 0.0);
  EXPECT_FALSE(std::signbit(elementary::cos_turns(0.25)));
  EXPECT_EQ(elementary::cos_turns(0.5), -1.0);
  EXPECT_EQ(elementary::cos_turns(0.75), 0.0);
  EXPECT_EQ(elementary::cos_turns(1.0), 1.0);
  for (double t = 0.0; t < 1.0; t += 0.0137) {
    const double later = t + 3.0;  // later - 3 is exact
    EXPECT_EQ(elementary::cos_turns(later), elementary::cos_turns(later - 3.0)) << t;
    EXPECT_NEAR(elementary::cos_turns(-t), elementary::cos_turns(t), 8e-16) << t;
  }
  EXPECT_TRUE(std::isnan(elementary::cos_turns(std::nan(""))));
  EXPECT_TRUE(std::isnan(elementary::cos_turns(HUGE_VAL)));
}

}  // namespace
