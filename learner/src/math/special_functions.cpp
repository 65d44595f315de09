// Special functions by argument reduction: a Taylor series of log Gamma about 2 for arguments near its zeros at
// 1 and 2, recurrences up to x >= 10, and Stirling-type asymptotic series (Bernoulli numbers) beyond.
#include "learner/math/special_functions.hpp"

#include "elementary/exponential.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace learner {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kEulerGamma = 0.5772156649015328606065121;
constexpr double kHalfLogTwoPi = 0.9189385332046727417803297;
constexpr double kAsymptoticFrom = 10.0;

// zeta(k) - 1 for k = 2..30, computed with mpmath at 40 digits (mpmath.zeta(k) - 1).
constexpr std::array<double, 29> kZetaMinusOne = {
    0.64493406684822643647,         0.2020569031595942854,           0.082323233711138191516,
    0.036927755143369926331,        0.017343061984449139715,         0.0083492773819228268398,
    0.0040773561979443393787,       0.0020083928260822144179,        0.00099457512781808533715,
    0.0004941886041194645587,       0.00024608655330804829864,       0.00012271334757848914675,
    0.000061248135058704829259,     0.000030588236307020493552,      0.000015282259408651871733,
    0.0000076371976378997622736,    0.0000038172932649998398565,     0.0000019082127165539389257,
    0.00000095396203387279611315,   0.00000047693298678780646312,    0.00000023845050272773299,
    0.00000011921992596531107307,   0.000000059608189051259479612,   0.000000029803503514652280186,
    0.000000014901554828365041235,  0.000000007450711789835429492,   0.0000000037253340247884570548,
    0.0000000018626597235130490064, 0.00000000093132743241966818287,
};

// Bernoulli numbers B_2, B_4, ..., B_20.
constexpr std::array<double, 10> kBernoulliEven = {
    1.0 / 6.0,       -1.0 / 30.0, 1.0 / 42.0,      -1.0 / 30.0,     5.0 / 66.0,
    -691.0 / 2730.0, 7.0 / 6.0,   -3617.0 / 510.0, 43867.0 / 798.0, -174611.0 / 330.0,
};

// log Gamma(2 + z) = (1 - gamma) z + sum_{k>=2} (-1)^k (zeta(k) - 1) z^k / k, for |z| <= 1/2 (terms < 4^-k / k).
double log_gamma_two_plus(double z) {
  double sum = 0.0;
  for (int k = 30; k >= 2; --k) {
    const double coefficient = ((k % 2 == 0) ? 1.0 : -1.0) * kZetaMinusOne[static_cast<unsigned>(k - 2)] / k;
    sum = (sum + coefficient) * z;
  }
  return (sum + (1.0 - kEulerGamma)) * z;
}

// Stirling's series for x >= 10: (x - 1/2) log x - x + log(2 pi)/2 + sum B_2k / (2k (2k - 1) x^(2k - 1)).
double log_gamma_stirling(double x) {
  const double inverse = 1.0 / x;
  const double inverse_squared = inverse * inverse;
  double series = 0.0;
  for (int k = 10; k >= 1; --k) {
    const double coefficient = kBernoulliEven[static_cast<unsigned>(k - 1)] / ((2.0 * k) * (2.0 * k - 1.0));
    series = series * inverse_squared + coefficient;
  }
  return (x - 0.5) * elementary::log(x) - x + kHalfLogTwoPi + series * inverse;
}

bool outside_domain(double x) { return !(x > 0.0); }

}  // namespace

double log_gamma(double x) {
  if (outside_domain(x)) return kNaN;
  if (x == kInfinity) return kInfinity;
  if (x >= kAsymptoticFrom) return log_gamma_stirling(x);
  if (x >= 2.5) {
    // log Gamma(x) = log Gamma(y) + log((x-1)(x-2)...(y)), with y in [1.5, 2.5); each y -= 1 is exact here.
    double y = x;
    double product = 1.0;
    while (y >= 2.5) {
      y -= 1.0;
      product *= y;
    }
    return log_gamma_two_plus(y - 2.0) + elementary::log(product);
  }
  if (x >= 1.5) return log_gamma_two_plus(x - 2.0);
  if (x >= 0.5) return log_gamma_two_plus(x - 1.0) - elementary::log1p(x - 1.0);
  // x < 1/2: log Gamma(x) = log Gamma(x + 1) - log x, with x + 1 in (1, 1.5) handled above (no cancellation).
  return log_gamma_two_plus(x) - elementary::log1p(x) - elementary::log(x);
}

double digamma(double x) {
  if (outside_domain(x)) return kNaN;
  if (x == kInfinity) return kInfinity;
  // psi(x) = psi(x + n) - sum_{k<n} 1/(x + k), up to x + n >= 10.
  double shift = 0.0;
  while (x < kAsymptoticFrom) {
    shift += 1.0 / x;
    x += 1.0;
  }
  // psi(x) ~ log x - 1/(2x) - sum B_2k / (2k x^2k).
  const double inverse_squared = 1.0 / (x * x);
  double series = 0.0;
  for (int k = 10; k >= 1; --k) {
    series = series * inverse_squared + kBernoulliEven[static_cast<unsigned>(k - 1)] / (2.0 * k);
  }
  return elementary::log(x) - 0.5 / x - series * inverse_squared - shift;
}

double trigamma(double x) {
  if (outside_domain(x)) return kNaN;
  if (x == kInfinity) return 0.0;
  // psi_1(x) = psi_1(x + n) + sum_{k<n} 1/(x + k)^2, up to x + n >= 10.
  double shift = 0.0;
  while (x < kAsymptoticFrom) {
    shift += 1.0 / (x * x);
    x += 1.0;
  }
  // psi_1(x) ~ 1/x + 1/(2x^2) + sum B_2k / x^(2k+1).
  const double inverse = 1.0 / x;
  const double inverse_squared = inverse * inverse;
  double series = 0.0;
  for (int k = 10; k >= 1; --k) {
    series = series * inverse_squared + kBernoulliEven[static_cast<unsigned>(k - 1)];
  }
  return inverse + 0.5 * inverse_squared + series * inverse_squared * inverse + shift;
}

}  // namespace learner
