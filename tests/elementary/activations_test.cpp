// elementary/activations.hpp against long double references: tanh, sigmoid and softplus within 4e-16 absolute,
// and the vectorised tanh bit-identical to the scalar one.
#include "elementary/activations.hpp"

#include <gtest/gtest.h>

#include <math.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace {

TEST(Activations, TanhSigmoidAndSoftplusWithinFourTimesTenToTheMinusSixteen) {
  double tanh_err = 0.0, sigmoid_err = 0.0, softplus_err = 0.0;
  for (double x = -40.0; x < 40.0; x += 0.000731) {
    tanh_err = std::fmax(tanh_err, std::fabs(elementary::tanh(x) - static_cast<double>(::tanhl(x))));
    const long double s = 1.0L / (1.0L + ::expl(-static_cast<long double>(x)));
    sigmoid_err = std::fmax(sigmoid_err, std::fabs(elementary::sigmoid(x) - static_cast<double>(s)));
    const long double sp = ::log1pl(::expl(-::fabsl(x))) + (x > 0 ? x : 0);
    softplus_err = std::fmax(softplus_err, std::fabs(elementary::softplus(x) - static_cast<double>(sp)) /
                                               std::fmax(1.0, std::fabs(static_cast<double>(sp))));
  }
  EXPECT_LE(tanh_err, 4e-16);
  EXPECT_LE(sigmoid_err, 4e-16);
  EXPECT_LE(softplus_err, 4e-16);
  // Small arguments keep their relative accuracy.
  EXPECT_NEAR(elementary::tanh(1e-10) / 1e-10, 1.0, 1e-15);
  EXPECT_EQ(elementary::tanh(0.0), 0.0);
  EXPECT_EQ(elementary::tanh(1e3), 1.0);
  EXPECT_EQ(elementary::tanh(-1e3), -1.0);
  EXPECT_EQ(elementary::sigmoid(1e4), 1.0);
  EXPECT_GE(elementary::sigmoid(-1e4), 0.0);
  EXPECT_TRUE(std::isnan(elementary::tanh(std::nan(""))));
}

TEST(Activations, TheVectorisedTanhIsBitIdenticalToTheScalarOne) {
  std::vector<double> x, y, slope;
  for (double v = -60.0; v < 60.0; v += 0.00917) x.push_back(v);
  x.insert(x.end(), {0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, HUGE_VAL, -HUGE_VAL});
  y.resize(x.size());
  slope.resize(x.size());
  elementary::tanh_with_slope(x.data(), y.data(), slope.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = elementary::tanh(x[i]);
    ASSERT_EQ(std::memcmp(&y[i], &t, sizeof t), 0) << x[i];
    ASSERT_EQ(slope[i], 1.0 - t * t) << x[i];
  }
}

}  // namespace
