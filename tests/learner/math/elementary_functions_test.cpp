// The learner's own elementary functions against long double references over wide sweeps: exp, log and log1p
// within 4 ulp, tanh and sigmoid and softplus within 4e-16 absolute; the edge cases (0, infinities, NaN,
// overflow, underflow) as the C library gives them; and power() exact for powers of two.
#include "learner/math/elementary_functions.hpp"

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

TEST(ElementaryFunctions, ExpWithinFourUlp) {
  double worst = 0.0;
  for (double x = -744.0; x < 709.7; x += 0.0123457) worst = std::fmax(worst, ulps(learner::det::exp(x), ::expl(x)));
  for (double x = -1e-3; x < 1e-3; x += 1.234e-6) worst = std::fmax(worst, ulps(learner::det::exp(x), ::expl(x)));
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(learner::det::exp(0.0), 1.0);
  EXPECT_EQ(learner::det::exp(710.0), HUGE_VAL);
  EXPECT_EQ(learner::det::exp(-746.0), 0.0);
  EXPECT_TRUE(std::isnan(learner::det::exp(std::nan(""))));
  EXPECT_GT(learner::det::exp(-740.0), 0.0) << "subnormal results are kept";
}

TEST(ElementaryFunctions, LogAndLog1pWithinFourUlp) {
  double worst = 0.0;
  for (double x = 1e-300; x < 1e300; x *= 1.0137) worst = std::fmax(worst, ulps(learner::det::log(x), ::logl(x)));
  for (double x = 0.5; x < 2.0; x += 1.37e-5) worst = std::fmax(worst, ulps(learner::det::log(x), ::logl(x)));
  EXPECT_LE(worst, 4.0);
  worst = 0.0;
  for (double x = -0.999; x < 10.0; x += 1.37e-4) worst = std::fmax(worst, ulps(learner::det::log1p(x), ::log1pl(x)));
  for (double x = 1e-300; x < 1e-3; x *= 1.05) {
    worst = std::fmax(worst, ulps(learner::det::log1p(x), ::log1pl(x)));
    worst = std::fmax(worst, ulps(learner::det::log1p(-x), ::log1pl(-x)));
  }
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(learner::det::log(1.0), 0.0);
  EXPECT_EQ(learner::det::log(0.0), -HUGE_VAL);
  EXPECT_EQ(learner::det::log(HUGE_VAL), HUGE_VAL);
  EXPECT_TRUE(std::isnan(learner::det::log(-1.0)));
  EXPECT_EQ(learner::det::log1p(-1.0), -HUGE_VAL);
}

TEST(ElementaryFunctions, TanhSigmoidAndSoftplusWithinFourTimesTenToTheMinusSixteen) {
  double tanh_err = 0.0, sigmoid_err = 0.0, softplus_err = 0.0;
  for (double x = -40.0; x < 40.0; x += 0.000731) {
    tanh_err = std::fmax(tanh_err, std::fabs(learner::det::tanh(x) - static_cast<double>(::tanhl(x))));
    const long double s = 1.0L / (1.0L + ::expl(-static_cast<long double>(x)));
    sigmoid_err = std::fmax(sigmoid_err, std::fabs(learner::det::sigmoid(x) - static_cast<double>(s)));
    const long double sp = ::log1pl(::expl(-::fabsl(x))) + (x > 0 ? x : 0);
    softplus_err = std::fmax(softplus_err, std::fabs(learner::det::softplus(x) - static_cast<double>(sp)) /
                                               std::fmax(1.0, std::fabs(static_cast<double>(sp))));
  }
  EXPECT_LE(tanh_err, 4e-16);
  EXPECT_LE(sigmoid_err, 4e-16);
  EXPECT_LE(softplus_err, 4e-16);
  // Small arguments keep their relative accuracy.
  EXPECT_NEAR(learner::det::tanh(1e-10) / 1e-10, 1.0, 1e-15);
  EXPECT_EQ(learner::det::tanh(0.0), 0.0);
  EXPECT_EQ(learner::det::tanh(1e3), 1.0);
  EXPECT_EQ(learner::det::tanh(-1e3), -1.0);
  EXPECT_EQ(learner::det::sigmoid(1e4), 1.0);
  EXPECT_GE(learner::det::sigmoid(-1e4), 0.0);
  EXPECT_TRUE(std::isnan(learner::det::tanh(std::nan(""))));
}

TEST(ElementaryFunctions, TheVectorisedTanhIsBitIdenticalToTheScalarOne) {
  std::vector<double> x, y, slope;
  for (double v = -60.0; v < 60.0; v += 0.00917) x.push_back(v);
  x.insert(x.end(), {0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, HUGE_VAL, -HUGE_VAL});
  y.resize(x.size());
  slope.resize(x.size());
  learner::det::tanh_with_slope(x.data(), y.data(), slope.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = learner::det::tanh(x[i]);
    ASSERT_EQ(std::memcmp(&y[i], &t, sizeof t), 0) << x[i];
    ASSERT_EQ(slope[i], 1.0 - t * t) << x[i];
  }
}

TEST(ElementaryFunctions, PowerIsRepeatedSquaring) {
  EXPECT_EQ(learner::det::power(2.0, 10), 1024.0);
  EXPECT_EQ(learner::det::power(0.5, 0), 1.0);
  EXPECT_NEAR(learner::det::power(0.999, 1000), std::pow(0.999, 1000), 1e-14);
}

}  // namespace
