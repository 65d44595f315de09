// tanh, the logistic sigmoid and softplus in double precision from elementary/exponential.hpp's cores: the training
// networks' activations, the same bits on every machine. Accuracy (tests/elementary/activations_test.cpp, against
// long double): within 4e-16 absolute.
#pragma once

#include <cstddef>

#include "elementary/exponential.hpp"

namespace elementary {

// tanh(x) = -m / (2 + m) with m = e^(-2|x|) - 1, sign restored; |x| beyond 22 gives +-1 as the formula does.
inline double tanh_core(double x) {
  const double y = -2.0 * __builtin_fabs(x);
  const double m = expm1_core(y < -44.0 ? -44.0 : y);
  return __builtin_copysign(-m / (2.0 + m), x);
}

// 1 / (1 + e^-x), x clamped to [-700, 700] (beyond which the result is 0 or 1 to double precision anyway).
inline double sigmoid_core(double x) {
  const double c = x > 700.0 ? 700.0 : (x < -700.0 ? -700.0 : x);
  return 1.0 / (1.0 + exp_core(-c));
}

// Hyperbolic tangent; NaN for NaN.
double tanh(double x);

// 1 / (1 + e^-x), without overflow for any x.
double sigmoid(double x);

// log(1 + e^x), without overflow for any x.
double softplus(double x);

// out[i] = tanh(in[i]) and slope[i] = 1 - out[i]^2 for n elements (no aliasing between the arrays): the same
// values as tanh_core, in passes the compiler vectorises.
void tanh_with_slope(const double* in, double* out, double* slope, std::size_t n);

}  // namespace elementary
