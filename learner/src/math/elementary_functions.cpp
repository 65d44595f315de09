#include "learner/math/elementary_functions.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace learner::det {
namespace {

constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000: k * kLn2Hi is exact for |k| < 2^11
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kInvLn2 = 1.44269504088896338700e+00;

}  // namespace

double exp(double x) {
  if (std::isnan(x)) return x;
  if (x > 709.782712893384) return std::numeric_limits<double>::infinity();
  if (x < -745.1332191019412) return 0.0;
  if (x >= -700.0 && x <= 700.0) return exp_core(x);
  // Near overflow or in the subnormal range: the same reduction, scaled by ldexp.
  const double k = std::floor(x * kInvLn2 + 0.5);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  return std::ldexp(exp_core(r), static_cast<int>(k));
}

double log(double x) {
  if (std::isnan(x) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (std::isinf(x)) return x;
  int k = 0;
  double m = std::frexp(x, &k);  // x = m 2^k, m in [0.5, 1)
  if (m < 0.70710678118654752440) {
    m *= 2.0;
    --k;
  }
  // log m = 2 atanh(s), s = (m - 1) / (m + 1), |s| < 0.1716: the odd series to s^23 (truncation below 1e-19).
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  double p = 1.0 / 23.0;
  for (int n = 21; n >= 1; n -= 2) p = 1.0 / n + s2 * p;
  const double kd = static_cast<double>(k);
  return kd * kLn2Hi + (2.0 * s * p + kd * kLn2Lo);
}

double log1p(double x) {
  if (std::isnan(x) || x < -1.0) return std::numeric_limits<double>::quiet_NaN();
  const double u = 1.0 + x;
  if (u == 1.0) return x;
  if (std::isinf(u)) return u;
  // log(u) * x / (u - 1) cancels the rounding of 1 + x (Goldberg's trick).
  return log(u) * (x / (u - 1.0));
}

double tanh(double x) { return x != x ? x : tanh_core(x); }

double sigmoid(double x) { return x != x ? x : sigmoid_core(x); }

double softplus(double x) { return log1p(exp(-std::fabs(x))) + (x > 0.0 ? x : 0.0); }

void tanh_with_slope(const double* __restrict in, double* __restrict out, double* __restrict slope, std::size_t n) {
  // slope holds the clamped exponent -2|x|, then m = e^(-2|x|) - 1, then the slope itself.
  for (std::size_t i = 0; i < n; ++i) slope[i] = std::max(-2.0 * __builtin_fabs(in[i]), -44.0);
  for (std::size_t i = 0; i < n; ++i) slope[i] = expm1_core(slope[i]);
  for (std::size_t i = 0; i < n; ++i) out[i] = __builtin_copysign(-slope[i] / (2.0 + slope[i]), in[i]);
  for (std::size_t i = 0; i < n; ++i) slope[i] = 1.0 - out[i] * out[i];
}

double power(double x, std::uint64_t n) {
  double result = 1.0;
  while (n != 0) {
    if ((n & 1u) != 0) result *= x;
    x *= x;
    n >>= 1;
  }
  return result;
}

}  // namespace learner::det
