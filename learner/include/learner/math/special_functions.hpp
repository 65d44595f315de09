// Log-gamma, digamma and trigamma for positive arguments: thread-safe (no global state, unlike std::lgamma,
// which writes signgam) and the same on every platform, for the Beta policy's log-density, entropy and Fisher
// information. Accuracy on [1e-3, 1e6]: 1e-12 relative, or 1e-14 absolute near a zero of the function.
#pragma once

namespace learner {

// Natural logarithm of the gamma function, log Gamma(x), for x > 0; +inf for x = +inf, NaN for x <= 0 or NaN.
double log_gamma(double x);

// Digamma psi(x) = d/dx log Gamma(x) for x > 0; +inf for x = +inf, NaN for x <= 0 or NaN.
double digamma(double x);

// Trigamma psi_1(x) = d^2/dx^2 log Gamma(x) for x > 0; 0 for x = +inf, NaN for x <= 0 or NaN.
double trigamma(double x);

}  // namespace learner
