// The project's samplers: uniform, normal (Box-Muller), Gamma (Marsaglia-Tsang) and Beta (ratio of Gammas), on
// elementary/'s exp, log and cos (never libm's), so a stream gives the same draws on every machine.
#include "kernel/random/samplers.hpp"

#include <cmath>

#include "elementary/exponential.hpp"
#include "elementary/trigonometric.hpp"
#include "hal/fatal.hpp"

namespace kernel::random {
namespace {

constexpr double kTwoToMinus53 = 0x1.0p-53;

// Marsaglia-Tsang for shape >= 1: a transformed normal proposal d * (1 + c z)^3 with a squeeze and a log test.
double gamma_variate_shape_at_least_one(RandomStream& stream, double shape) {
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double z = 0.0;
    double t = 0.0;
    do {
      z = standard_normal(stream);
      t = 1.0 + c * z;
    } while (t <= 0.0);
    const double v = t * t * t;
    const double u = uniform_open01(stream);
    const double z2 = z * z;
    // The squeeze accepts about 98% of proposals without a logarithm.
    if (u < 1.0 - 0.0331 * z2 * z2) return d * v;
    if (elementary::log(u) < 0.5 * z2 + d * (1.0 - v + elementary::log(v))) return d * v;
  }
}

}  // namespace

double uniform01(RandomStream& stream) { return static_cast<double>(stream.next_u64() >> 11) * kTwoToMinus53; }

double uniform_open01(RandomStream& stream) {
  return (static_cast<double>(stream.next_u64() >> 11) + 0.5) * kTwoToMinus53;
}

double standard_normal(RandomStream& stream) {
  const double radius_source = uniform_open01(stream);
  const double angle_source = uniform01(stream);
  return std::sqrt(-2.0 * elementary::log(radius_source)) * elementary::cos_turns(angle_source);
}

double log_gamma_variate(RandomStream& stream, double shape) {
  IMIN_ASSERT(shape > 0.0 && std::isfinite(shape), "Gamma shape must be positive and finite");
  if (shape >= 1.0) return elementary::log(gamma_variate_shape_at_least_one(stream, shape));
  // Boost for shape < 1: Gamma(k) = Gamma(k + 1) * U^(1/k), in logarithms so U^(1/k) cannot underflow.
  const double log_boosted = elementary::log(gamma_variate_shape_at_least_one(stream, shape + 1.0));
  return log_boosted + elementary::log(uniform_open01(stream)) / shape;
}

double gamma_variate(RandomStream& stream, double shape) {
  IMIN_ASSERT(shape > 0.0 && std::isfinite(shape), "Gamma shape must be positive and finite");
  if (shape >= 1.0) return gamma_variate_shape_at_least_one(stream, shape);
  return elementary::exp(log_gamma_variate(stream, shape));
}

double beta_variate(RandomStream& stream, double a, double b) {
  const double log_x = log_gamma_variate(stream, a);
  const double log_y = log_gamma_variate(stream, b);
  // X / (X + Y) = 1 / (1 + exp(log Y - log X)); exp overflows to +inf for a huge ratio, giving exactly 0.
  return 1.0 / (1.0 + elementary::exp(log_y - log_x));
}

}  // namespace kernel::random
