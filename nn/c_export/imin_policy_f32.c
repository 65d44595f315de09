/* The float32 kernel of the C header `imin export` writes for a float network: nn/'s tanh_f32 operation for
   operation (its constants are nn/tanh_f32_constants.hpp's, as exact hexadecimal literals), the other activations
   and the dense layer, as real C99 source. The exporter (apps/imin/formats/c_header_export.cpp) copies the text
   between the markers into every header, with "imin_policy" replaced by the header's prefix and the network's
   infer function written at the infer marker. It is compiled and tested as itself against nn/ (tests/nn/
   c_export_test.cpp on the host; tests/embedded for the Cortex-M4). It calls no libm function, so a Cortex-M4F
   gives the host's bits. */
#include <stdint.h>
#include <string.h>

/* imin-export: begin */
/* e^y = 2^k e^r, k = round(y / ln 2), r = y - k ln 2 in two parts: exp's reduction, as nn/ computes it. Returns
   e^r and writes k (two's complement) to *k_out. */
static inline float imin_policy_exp_reduced(float y, uint32_t* k_out) {
  uint32_t shifted_bits, magic_bits;
  float shifted, k, r, q;
  const float magic = 0x1.8p+23f;
  shifted = y * 0x1.715476p+0f + magic;
  k = shifted - magic;
  r = (y - k * 0x1.62ep-1f) - k * 0x1.0bfbe8p-15f;
  q = 0x1.6d10fcp-10f;
  q = q * r + 0x1.120b62p-7f;
  q = q * r + 0x1.55551ap-5f;
  q = q * r + 0x1.5554dep-3f;
  q = q * r + 0x1p-1f;
  memcpy(&shifted_bits, &shifted, 4);
  memcpy(&magic_bits, &magic, 4);
  *k_out = shifted_bits - magic_bits;
  return (r + 1.0f) + (r * r) * q;
}

/* tanh as nn/ computes it (nn::tanh_f32), operation for operation: with IEEE single precision and no
   fused multiply-add (-ffp-contract=off, GCC's default in ISO C modes) it gives nn/'s bits. */
static inline float imin_policy_tanh(float x) {
  float y, s, p, q, t;
  y = 0x1.20a3d8p+3f < x ? 0x1.20a3d8p+3f : x;
  y = y < -0x1.20a3d8p+3f ? -0x1.20a3d8p+3f : y;
  s = y * y;
  p = 0x1.426398p-36f;
  p = p * s + -0x1.b8698ep-27f;
  p = p * s + 0x1.377e7ep-17f;
  p = p * s + 0x1.7f1904p-9f;
  p = p * s + 0x1.08a0a6p-3f;
  p = p * s + 0x1p+0f;
  q = 0x1.dee996p-13f;
  q = q * s + 0x1.857aaep-6f;
  q = q * s + 0x1.d9a592p-2f;
  q = q * s + 0x1p+0f;
  t = (y * p) / q;
  t = 1.0f < t ? 1.0f : t;
  return t < -1.0f ? -1.0f : t;
}

/* e^x as nn/ computes it (nn::exp_f32, nn/src/exp_log_f32.cpp), operation for operation: tanh's reduction, and 2^k
   as two powers of two so that a subnormal result is rounded once. */
static inline float imin_policy_exp(float x) {
  uint32_t k_bits, biased, half, a_bits, b_bits;
  float y, e_r, scale_a, scale_b;
  y = 0x1.64p+6f < x ? 0x1.64p+6f : x;
  y = y < -0x1.ap+6f ? -0x1.ap+6f : y;
  e_r = imin_policy_exp_reduced(y, &k_bits);
  biased = k_bits + 256u;
  half = biased >> 1;
  a_bits = (half - 1u) << 23;
  b_bits = (biased - half - 1u) << 23;
  memcpy(&scale_a, &a_bits, 4);
  memcpy(&scale_b, &b_bits, 4);
  return (e_r * scale_a) * scale_b;
}

/* log(1 + x) as nn/ computes it (nn::log1p_f32), operation for operation. */
static inline float imin_policy_log1p(float x) {
  uint32_t bits, m_bits;
  int32_t k;
  float u, m, f, c, half_square, s, z, p, r, kf;
  const uint32_t infinity_bits = 0x7f800000u, nan_bits = 0x7fc00000u;
  float infinity, nan;
  memcpy(&infinity, &infinity_bits, 4);
  memcpy(&nan, &nan_bits, 4);
  if (!(x >= -1.0f)) return x - x + nan;
  if (x == infinity) return x;
  u = 1.0f + x;
  if (u == 1.0f) return x;
  if (u == 0.0f) return -infinity;
  memcpy(&bits, &u, 4);
  m_bits = (bits & 0x007fffffu) | 0x3f800000u;
  memcpy(&m, &m_bits, 4);
  k = (int32_t)(bits >> 23) - 127;
  if (m > 0x1.6a09e6p+0f) {
    m = m * 0.5f;
    k += 1;
  }
  f = x;
  c = 0.0f;
  if (k != 0) {
    f = m - 1.0f;
    c = (k > 0 ? 1.0f - (u - x) : x - (u - 1.0f)) / u;
  }
  half_square = 0.5f * f * f;
  s = f / (2.0f + f);
  z = s * s;
  p = 0x1.c71c72p-3f;
  p = p * z + 0x1.24924ap-2f;
  p = p * z + 0x1.99999ap-2f;
  p = p * z + 0x1.555556p-1f;
  r = z * p;
  kf = (float)k;
  return kf * 0x1.62ep-1f + (f - (half_square - (s * (half_square + r) + (kf * 0x1.0bfbe8p-15f + c))));
}

/* -|x|, by the sign bit (as -std::fabs). */
static inline float imin_policy_minus_abs(float x) {
  uint32_t bits;
  memcpy(&bits, &x, 4);
  bits |= 0x80000000u;
  memcpy(&x, &bits, 4);
  return x;
}

static inline float imin_policy_activate(int kind, float x) {
  switch (kind) {
    case 1: return x > 0.0f ? x : 0.0f;
    case 2: return imin_policy_tanh(x);
    case 3: return 1.0f / (1.0f + imin_policy_exp(-x));
    case 4: return imin_policy_log1p(imin_policy_exp(imin_policy_minus_abs(x))) + (x > 0.0f ? x : 0.0f);
    default: return x;
  }
}

static inline void imin_policy_dense(const float* w, const float* b, int inputs, int outputs, int kind,
                                   const float* x, float* y) {
  for (int o = 0; o < outputs; ++o) {
    float sum = b[o];
    for (int i = 0; i < inputs; ++i) sum += w[o * inputs + i] * x[i];
    y[o] = imin_policy_activate(kind, sum);
  }
}

/* imin-export: infer */
/* imin-export: end */
