#include "elementary/exponential.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace elementary {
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

double power(double x, std::uint64_t n) {
  double result = 1.0;
  while (n != 0) {
    if ((n & 1u) != 0) result *= x;
    x *= x;
    n >>= 1;
  }
  return result;
}

double pow(double x, double y) {
  if (std::isnan(x) || std::isnan(y) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (y == 0.0 || x == 1.0) return 1.0;
  if (x == 0.0) return y > 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return exp(y * log(x));
}

}  // namespace elementary
