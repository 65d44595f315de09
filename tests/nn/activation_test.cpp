// Activations: float32 against double precision, and the fixed-point tables' worst-case error over every int16 input.
#include "nn/activation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using nn::Activation;

double reference(Activation kind, double x) {
  switch (kind) {
    case Activation::identity:
      return x;
    case Activation::relu:
      return x > 0 ? x : 0;
    case Activation::tanh:
      return std::tanh(x);
    case Activation::sigmoid:
      return 1.0 / (1.0 + std::exp(-x));
    case Activation::softplus:
      return std::log1p(std::exp(-std::fabs(x))) + std::fmax(x, 0.0);
  }
  return x;
}

TEST(Activation, Float32MatchesDoublePrecision) {
  for (const Activation kind :
       {Activation::identity, Activation::relu, Activation::tanh, Activation::sigmoid, Activation::softplus}) {
    for (int k = -4000; k <= 4000; ++k) {
      const float x = static_cast<float>(k) / 200.0f;
      const double expected = reference(kind, x);
      // tanh: its bound over every float (tests/nn/tanh_f32_test.cpp), 6.24 units of 2^-24 below 1.
      const double tolerance = kind == Activation::tanh ? 6.24 * 0x1p-24 : 2e-7;
      EXPECT_NEAR(nn::activate(kind, x), expected, tolerance * std::fmax(1.0, std::fabs(expected)))
          << static_cast<int>(kind) << " at " << x;
    }
  }
  EXPECT_NEAR(nn::activate(Activation::softplus, 100.0f), 100.0f, 1e-5);  // no overflow of e^x
  EXPECT_GT(nn::activate(Activation::softplus, -100.0f), 0.0f);
}

// Worst |fixed(x) - f(x)| over every int16 input x of the activation's input format, in units of its output
// format: tanh and sigmoid Q3.12 in and Q1.14 out, softplus Q3.12 in and out, relu and identity the same format.
int worst_error_units(Activation kind) {
  const int out_frac = nn::is_q16_table(kind) ? nn::kTableOutputFracBits : nn::kActivationFracBits;
  const double in_scale = 4096.0, out_scale = std::ldexp(1.0, out_frac);
  int worst = 0;
  for (int raw = -32768; raw <= 32767; ++raw) {
    const double exact = std::fmin(32767.0, std::fmax(-32768.0, reference(kind, raw / in_scale) * out_scale));
    const double fixed = nn::activate_fixed(kind, static_cast<std::int16_t>(raw), out_frac);
    worst = std::max(worst, static_cast<int>(std::ceil(std::fabs(fixed - exact))));
  }
  return worst;
}

TEST(Activation, FixedPointTablesStayWithinTheirDocumentedErrors) {
  const int tanh_error = worst_error_units(Activation::tanh);
  const int sigmoid_error = worst_error_units(Activation::sigmoid);
  const int softplus_error = worst_error_units(Activation::softplus);
  std::printf("worst-case errors: tanh %d and sigmoid %d units of 2^-14, softplus %d units of 2^-12\n", tanh_error,
              sigmoid_error, softplus_error);
  EXPECT_LE(tanh_error, 3);
  EXPECT_LE(sigmoid_error, 1);
  EXPECT_LE(softplus_error, 3);
  EXPECT_EQ(worst_error_units(Activation::relu), 0);
  EXPECT_EQ(worst_error_units(Activation::identity), 0);
}

TEST(Activation, FixedPointKnotsAreExactTableValues) {
  EXPECT_EQ(nn::activate_fixed(Activation::tanh, 0, 14), 0);
  EXPECT_EQ(nn::activate_fixed(Activation::sigmoid, 0, 14), 8192);
  EXPECT_EQ(nn::activate_fixed(Activation::softplus, 0, 12), 2839);  // log 2 * 4096 = 2839.09
  EXPECT_EQ(nn::activate_fixed(Activation::tanh, 32767, 14), 16384);
  EXPECT_EQ(nn::activate_fixed(Activation::tanh, -32768, 14), -16384);
  EXPECT_EQ(nn::activate_fixed(Activation::tanh, 4096, 14), 12478);  // tanh(1) x 2^14 = 12477.8, a knot
}

}  // namespace
