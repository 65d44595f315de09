#include "elementary/trigonometric.hpp"

#include <cmath>
#include <limits>

namespace elementary {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

// (-1)^(j+1) / (2j + 3)!, j = 0..7: sin(a) = a + a s S(s), s = a^2.
constexpr double kSin[8] = {-1.0 / 6.0,        1.0 / 120.0,        -1.0 / 5040.0,          1.0 / 362880.0,
                            -1.0 / 39916800.0, 1.0 / 6227020800.0, -1.0 / 1307674368000.0, 1.0 / 355687428096000.0};
// (-1)^(j+1) / (2j + 2)!, j = 0..8: cos(a) = 1 + s C(s).
constexpr double kCos[9] = {-1.0 / 2.0,
                            1.0 / 24.0,
                            -1.0 / 720.0,
                            1.0 / 40320.0,
                            -1.0 / 3628800.0,
                            1.0 / 479001600.0,
                            -1.0 / 87178291200.0,
                            1.0 / 20922789888000.0,
                            -1.0 / 6402373705728000.0};

// sin(h pi / 2) and cos(h pi / 2) for h in [0, 0.5] (angles up to pi / 4): Taylor series to a^17 and a^18, whose
// first omitted terms are below 1e-19.
double sin_quarter_turns(double h) {
  const double a = h * kHalfPi;
  const double s = a * a;
  double p = kSin[7];
  for (int j = 6; j >= 0; --j) p = p * s + kSin[j];
  return a + (a * s) * p;
}

double cos_quarter_turns(double h) {
  const double a = h * kHalfPi;
  const double s = a * a;
  double p = kCos[8];
  for (int j = 7; j >= 0; --j) p = p * s + kCos[j];
  return 1.0 + s * p;
}

// cos(g pi / 2) and sin(g pi / 2) for g in [0, 1): past g = 1/2 by the complement 1 - g, exact there.
double cos_of_quarter(double g) { return g <= 0.5 ? cos_quarter_turns(g) : sin_quarter_turns(1.0 - g); }
double sin_of_quarter(double g) { return g <= 0.5 ? sin_quarter_turns(g) : cos_quarter_turns(1.0 - g); }

}  // namespace

double cos_turns(double t) {
  if (!(t - t == 0.0)) return std::numeric_limits<double>::quiet_NaN();  // NaN or an infinity
  const double fraction = t - std::floor(t);                             // in [0, 1], exact for t >= 0
  const double quarters = 4.0 * fraction;                                // exact
  const double whole = std::floor(quarters);
  const double g = quarters - whole;  // exact, in [0, 1)
  double result = 0.0;
  switch (static_cast<int>(whole) & 3) {
    case 0:
      result = cos_of_quarter(g);
      break;
    case 1:
      result = -sin_of_quarter(g);
      break;
    case 2:
      result = -cos_of_quarter(g);
      break;
    default:
      result = sin_of_quarter(g);
      break;
  }
  return result + 0.0;  // a quarter turn gives +0, not -0
}

}  // namespace elementary
