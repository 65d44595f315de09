// nn/'s float32 exponential and log1p, from +, -, * and / (no FMA: the tree builds with -ffp-contract=off), so a
// sigmoid or softplus layer and the Beta head give the same bits on every machine and in the exported C header,
// which computes them operation for operation (nn/c_export/imin_policy_f32.c). libm's expf and log1pf differ by
// implementation and, on x86-64, by processor.
//
// exp: e^x = 2^k e^r, k = round(x / ln 2), r = x - k ln 2 in two parts (Cody-Waite), e^r = 1 + r + r^2 Q(r) with
// the reduction and Q of nn/tanh_f32_constants.hpp; 2^k as two powers of two, so that a subnormal result is rounded
// once, by the last product. log1p: u = 1 + x = m 2^k with m in [sqrt(1/2), sqrt(2)), f = m - 1 exact, and
// log(1 + f) = f - (f^2/2 - s (f^2/2 + R)) with s = f / (2 + f) and R = 2 s^2/3 + 2 s^4/5 + ... to s^8 (the odd
// series of 2 atanh s), plus k ln 2 and the rounding of 1 + x divided by u, so that the exact f carries the result
// (the arrangement of the classic libm log1p; our own series). Errors over every float are held by
// tests/nn/exp_log_f32_test.cpp.
#include <cstdint>

#include "nn/activation.hpp"
#include "nn/tanh_f32_constants.hpp"

namespace nn {
namespace {

float float_of(std::uint32_t bits) { return __builtin_bit_cast(float, bits); }
std::uint32_t bits_of(float x) { return __builtin_bit_cast(std::uint32_t, x); }

constexpr float kExpHigh = 89.0f;   // e^89 overflows float32
constexpr float kExpLow = -104.0f;  // e^-104 rounds to 0
constexpr float kSqrtTwo = 0x1.6a09e6p+0f;
// 2 / (2j + 3), j = 0..3: R = s^2 L(s^2).
constexpr float kLog[4] = {0x1.555556p-1f, 0x1.99999ap-2f, 0x1.24924ap-2f, 0x1.c71c72p-3f};

}  // namespace

float exp_f32(float x) {
  namespace C = tanh_f32_constants;
  float y = kExpHigh < x ? kExpHigh : x;  // NaN passes both clamps
  y = y < kExpLow ? kExpLow : y;
  const float shifted = y * C::kLog2E + C::kRoundShift;
  const float k = shifted - C::kRoundShift;
  const float r = (y - k * C::kLn2Hi) - k * C::kLn2Lo;
  float q = C::kQ[4];
  for (int j = 3; j >= 0; --j) q = q * r + C::kQ[j];
  const float e_r = (r + 1.0f) + (r * r) * q;
  // k + 256 is in [106, 384]; 2^k = 2^(h - 128) 2^(k - h + 128), h = (k + 256) / 2, both normal.
  const std::uint32_t biased = bits_of(shifted) - bits_of(C::kRoundShift) + 256u;
  const std::uint32_t half = biased >> 1;
  return (e_r * float_of((half - 1u) << 23)) * float_of((biased - half - 1u) << 23);
}

float log1p_f32(float x) {
  if (!(x >= -1.0f)) return x - x + __builtin_nanf("");  // below -1 or NaN
  if (x == __builtin_inff()) return x;
  const float u = 1.0f + x;
  if (u == 1.0f) return x;
  if (u == 0.0f) return -__builtin_inff();
  // u = m 2^k with m in [sqrt(1/2), sqrt(2)); u is normal (1 + x for x >= -1 is 0 or at least 2^-24).
  const std::uint32_t bits = bits_of(u);
  float m = float_of((bits & 0x007fffffu) | 0x3f800000u);  // in [1, 2)
  std::int32_t k = static_cast<std::int32_t>(bits >> 23) - 127;
  if (m > kSqrtTwo) {
    m = m * 0.5f;
    k += 1;
  }
  // f = m - 1, exact; where k = 0 it is x itself (1 + x unrounded). Otherwise c carries the rounding of 1 + x,
  // relative to u: log(1 + x) = log(u) + c.
  float f = x;
  float c = 0.0f;
  if (k != 0) {
    f = m - 1.0f;
    c = (k > 0 ? 1.0f - (u - x) : x - (u - 1.0f)) / u;
  }
  // log(1 + f) = 2 atanh(s), s = f / (2 + f), written as f - (f^2/2 - s (f^2/2 + R)), R = s^2 L(s^2), so that the
  // exact f carries the result and s's rounding only its small correction.
  const float half_square = 0.5f * f * f;
  const float s = f / (2.0f + f);
  const float z = s * s;
  float p = kLog[3];
  for (int j = 2; j >= 0; --j) p = p * z + kLog[j];
  const float r = z * p;
  const float kf = static_cast<float>(k);
  return kf * tanh_f32_constants::kLn2Hi +
         (f - (half_square - (s * (half_square + r) + (kf * tanh_f32_constants::kLn2Lo + c))));
}

}  // namespace nn
