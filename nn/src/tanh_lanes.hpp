// The float32 tanh of nn/, written once for a scalar float and for GCC vector types of floats (one sample per
// lane), so the scalar reference kernel and every SIMD kernel perform the same IEEE operations in the same order
// and agree bit for bit. Internal to nn/src: each translation unit that includes it gets its own copy (an
// anonymous namespace), so code compiled for AVX-512 is never merged with the baseline build's.
//
// The method, for a = |x| (the sign is put back at the end, so tanh(-x) = -tanh(x) exactly, and -0 stays -0):
//   a < 0.75:  tanh(a) = a + a s P(s), s = a^2, P of degree 5 (Chebyshev interpolant, near-minimax);
//   a >= 0.75: tanh(a) = 1 - 2 / (e^(2a) + 1), with e^y = 2^k e^r, k = round(y / ln 2), r = y - k ln 2 in two
//              parts (Cody-Waite), e^r = 1 + r + r^2 Q(r), Q of degree 4; y is clamped to 20, past which tanh
//              rounds to 1 in float32.
// Both branches are computed and one is selected, so a vector has no branch. NaN propagates (every comparison
// that selects is false for NaN and picks the operand that carries it). No multiply is fused with an add
// (the tree builds with -ffp-contract=off). Constants: nn/tanh_f32_constants.hpp. The error against
// double precision over every float, held by tests/nn/tanh_f32_test.cpp, is at most 1.04 units in the last place.
#pragma once

#include <cstdint>

#include "nn/tanh_f32_constants.hpp"

namespace nn {
namespace {

// The unsigned integer type with the lanes of float type F: std::uint32_t for float, a vector for a vector.
template <class F>
struct LaneBits {
  typedef std::uint32_t __attribute__((vector_size(sizeof(F)))) type;
};
template <>
struct LaneBits<float> {
  using type = std::uint32_t;
};

// `c` in every lane. c - 0 is c for every float, -0 included (0 + c would turn -0 into +0).
template <class F>
inline F splat(float c) {
  return c - F{};
}

// The bits of `x`, lane by lane, and back.
template <class F>
inline typename LaneBits<F>::type bits_of(F x) {
  return __builtin_bit_cast(typename LaneBits<F>::type, x);
}
template <class F>
inline F float_of(typename LaneBits<F>::type b) {
  return __builtin_bit_cast(F, b);
}

// tanh(x), lane by lane; see the file comment for the method and its error.
template <class F>
inline F tanh_lanes(F x) {
  namespace C = tanh_f32_constants;
  using U = typename LaneBits<F>::type;
  const U bits = bits_of(x);
  const U sign = bits & 0x80000000u;
  const F a = float_of<F>(bits & 0x7fffffffu);

  // Small |x|: the odd polynomial, Horner in s.
  const F s = a * a;
  F p = splat<F>(C::kP[5]);
  for (int j = 4; j >= 0; --j) p = p * s + C::kP[j];
  const F small = a + (a * s) * p;

  // Large |x|: through e^(2a). The clamp keeps NaN (20 < NaN is false).
  F y = a + a;
  y = C::kClamp < y ? splat<F>(C::kClamp) : y;
  const F shifted = y * C::kLog2E + C::kRoundShift;  // round(y / ln 2) in the low mantissa bits
  const F k = shifted - C::kRoundShift;
  const F r = (y - k * C::kLn2Hi) - k * C::kLn2Lo;
  F q = splat<F>(C::kQ[4]);
  for (int j = 3; j >= 0; --j) q = q * r + C::kQ[j];
  const F e_r = (r + 1.0f) + (r * r) * q;
  // 2^k from k's bits (0 <= k <= 29): unsigned arithmetic, so a NaN's garbage bits are not undefined behaviour.
  const U two_k = (bits_of(shifted) - bits_of(C::kRoundShift) + 127u) << 23;
  const F e = e_r * float_of<F>(two_k);
  const F large = 1.0f - 2.0f / (e + 1.0f);

  const F magnitude = a < C::kSmallLimit ? small : large;
  return float_of<F>(bits_of(magnitude) | sign);
}

}  // namespace
}  // namespace nn
