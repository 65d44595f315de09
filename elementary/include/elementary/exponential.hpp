// The exponential and the logarithm, built from +, -, *, / and exact scalings only (no FMA: the tree builds with
// -ffp-contract=off), so that they give the same bits on every machine: glibc's exp, log, pow and expm1 pick an FMA
// variant at run time on processors that have it, and aarch64's libm is another implementation again. The kernel's
// samplers and drivers, the learner's training and the int16 quantizer use these, never libm's. Accuracy (held by
// tests/elementary/exponential_test.cpp against long double): exp, log and log1p within 4 ulp; pow as documented.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace elementary {

// The branch-free core the functions below share, inline so that loops over arrays vectorise: for y in
// [-700, 700], y = k ln 2 + r with k = round(y / ln 2) (by the 1.5 * 2^52 trick, exact in round-to-nearest) and
// r in two parts (Cody and Waite), so e^y = 2^k (1 + p) with p = e^r - 1 by its Taylor series to r^14 / 14!
// (truncation below 2e-17 relative on |r| <= ln(2) / 2).
struct ExpReduced {
  double scale;  // 2^k, exact
  double p;      // e^r - 1
};
inline ExpReduced exp_reduced(double y) {
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // k * kLn2Hi is exact for |k| < 2^11
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double shifted = y * kInvLn2 + kShift;
  const double k = shifted - kShift;
  const double r = (y - k * kLn2Hi) - k * kLn2Lo;
  double p = 1.1470745597729725e-11;
  p = p * r + 1.6059043836821613e-10;
  p = p * r + 2.08767569878681e-09;
  p = p * r + 2.505210838544172e-08;
  p = p * r + 2.755731922398589e-07;
  p = p * r + 2.7557319223985893e-06;
  p = p * r + 2.48015873015873e-05;
  p = p * r + 0.0001984126984126984;
  p = p * r + 0.001388888888888889;
  p = p * r + 0.008333333333333333;
  p = p * r + 0.041666666666666664;
  p = p * r + 0.16666666666666666;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r;
  // shifted and kShift share their exponent, so their bit patterns differ by k exactly.
  const std::int64_t ki =
      static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(shifted) - std::bit_cast<std::uint64_t>(kShift));
  return {std::bit_cast<double>(static_cast<std::uint64_t>(ki + 1023) << 52), p};
}

// e^y - 1 for y in [-700, 700]: 2^k p + (2^k - 1), accurate relative to the result near 0.
inline double expm1_core(double y) {
  const ExpReduced e = exp_reduced(y);
  return e.scale * e.p + (e.scale - 1.0);
}

// e^y for y in [-700, 700].
inline double exp_core(double y) {
  const ExpReduced e = exp_reduced(y);
  return e.scale * (1.0 + e.p);
}

// e^x; +inf above 709.78, 0 below -745.13, NaN for NaN.
double exp(double x);

// Natural logarithm for x > 0; -inf at 0, NaN below 0 or for NaN, +inf at +inf.
double log(double x);

// log(1 + x) for x > -1, accurate for small x.
double log1p(double x);

// x^n for an integer n >= 0 by repeated squaring (Adam's bias corrections).
double power(double x, std::uint64_t n);

// x^y for x >= 0 as e^(y log x): 0^y is 0 for y > 0 and 1 for y = 0, 1^y and x^0 are 1, NaN for x < 0 or a NaN.
// The relative error is within 4 ulp plus |y ln x| times 1e-16 (log's error carried by the exponent).
double pow(double x, double y);

}  // namespace elementary
