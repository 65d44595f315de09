// Samplers over a RandomStream: the project's own uniform, normal, Gamma and Beta variates, identical on every
// standard library (std::*_distribution are implementation-defined and never used). Each draw consumes a
// documented number of 64-bit draws, so a stream position fully determines the values that follow.
#pragma once

#include "kernel/random/random_stream.hpp"

namespace kernel::random {

// Uniform on [0, 1) with 53 random bits (one draw): (bits >> 11) * 2^-53.
double uniform01(RandomStream& stream);

// Uniform on the open interval (0, 1) with 53 random bits (one draw): ((bits >> 11) + 0.5) * 2^-53.
double uniform_open01(RandomStream& stream);

// Standard normal N(0, 1) by the Box-Muller transform (two draws; the sine partner is discarded).
double standard_normal(RandomStream& stream);

// Gamma(shape, 1) for shape > 0 by Marsaglia and Tsang (2000); shape < 1 uses Gamma(shape + 1) * U^(1/shape).
// Rejection makes the number of draws variable (about 2.1 per variate for shape >= 1).
double gamma_variate(RandomStream& stream, double shape);

// Natural logarithm of a Gamma(shape, 1) variate, accurate even when the variate itself underflows (tiny shape).
double log_gamma_variate(RandomStream& stream, double shape);

// Beta(a, b) on [0, 1] for a, b > 0 as X / (X + Y), X ~ Gamma(a), Y ~ Gamma(b), computed from the logarithms so
// that small shapes neither underflow nor divide zero by zero; X is drawn before Y.
double beta_variate(RandomStream& stream, double a, double b);

}  // namespace kernel::random
