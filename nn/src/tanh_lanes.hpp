// The float32 tanh of nn/, written once for a scalar float and for GCC vector types of floats (one sample per
// lane), so the scalar reference kernel and every SIMD kernel perform the same IEEE operations in the same order
// and agree bit for bit. Internal to nn/src: each translation unit that includes it gets its own copy (an
// anonymous namespace), so code compiled for AVX-512 is never merged with the baseline build's.
//
// The method: x is clamped to +-kTanhClamp (9.02; float32's tanh is 1 from 9.011 on), then
//   tanh(x) ~ x P(s) / Q(s), s = x^2, P of degree 5 and Q of degree 3 in s, P(0) = Q(0) = 1,
// a rational fit of least relative error (tools/gen-tanh-coefficients.py), both polynomials by Horner, and the
// quotient clamped to [-1, 1] (rounding can put it one unit above 1 near x = 8). 23 operations and no branch; x P(s)
// is odd in x bit for bit, so tanh(-x) = -tanh(x) exactly and -0 stays -0; tiny x give x (P and Q round to 1).
// NaN propagates (every comparison that clamps is false for NaN and keeps the operand that carries it). No multiply
// is fused with an add (the tree builds with -ffp-contract=off). Constants: nn/tanh_f32_constants.hpp. The error
// against double precision over every float, held by tests/nn/tanh_f32_test.cpp, is at most 6.24 units in the last
// place (largest just below 1, where a unit is 6e-8: 3.7e-7 absolute at most).
#pragma once

#include "nn/tanh_f32_constants.hpp"

namespace nn {
namespace {

// `c` in every lane. c - 0 is c for every float, -0 included (0 + c would turn -0 into +0).
template <class F>
inline F splat(float c) {
  return c - F{};
}

// tanh(x), lane by lane; see the file comment for the method and its error.
template <class F>
inline F tanh_lanes(F x) {
  namespace C = tanh_f32_constants;
  F y = C::kTanhClamp < x ? splat<F>(C::kTanhClamp) : x;
  y = y < -C::kTanhClamp ? splat<F>(-C::kTanhClamp) : y;
  const F s = y * y;
  F p = splat<F>(C::kTanhP[5]);
  for (int j = 4; j >= 0; --j) p = p * s + C::kTanhP[j];
  F q = splat<F>(C::kTanhQ[3]);
  for (int j = 2; j >= 0; --j) q = q * s + C::kTanhQ[j];
  const F t = (y * p) / q;
  const F upper = 1.0f < t ? splat<F>(1.0f) : t;
  return upper < -1.0f ? splat<F>(-1.0f) : upper;
}

}  // namespace
}  // namespace nn
