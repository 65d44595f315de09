/* The float32 kernel of the C header `imin export` writes for a float network: nn/'s tanh_f32 operation for
   operation (its constants are nn/tanh_f32_constants.hpp's, as exact hexadecimal literals), the other activations
   and the dense layer, as real C99 source. The exporter (apps/imin/formats/c_header_export.cpp) copies the text
   between the markers into every header, with "imin_policy" replaced by the header's prefix and the network's
   infer function written at the infer marker. It is compiled and tested as itself against nn/ (tests/nn/
   c_export_test.cpp on the host; tests/embedded for the Cortex-M4). */
#include <math.h>
#include <stdint.h>
#include <string.h>

/* imin-export: begin */
/* tanh as nn/ computes it (nn::tanh_f32), operation for operation: with IEEE single precision and no
   fused multiply-add (-ffp-contract=off, GCC's default in ISO C modes) it gives nn/'s bits. */
static inline float imin_policy_tanh(float x) {
  uint32_t bits, magnitude_bits, magic_bits, two_k_bits;
  float a, s, p, small, y, shifted, k, r, q, e_r, two_k, e, large, magnitude;
  const float magic = 0x1.8p+23f;
  memcpy(&bits, &x, 4);
  magnitude_bits = bits & 0x7fffffffu;
  memcpy(&a, &magnitude_bits, 4);
  s = a * a;
  p = 0x1.f4908ap-10f;
  p = p * s + -0x1.03f99ap-7f;
  p = p * s + 0x1.622538p-6f;
  p = p * s + -0x1.b9d7aep-5f;
  p = p * s + 0x1.111042p-3f;
  p = p * s + -0x1.555554p-2f;
  small = a + (a * s) * p;
  y = a + a;
  y = 0x1.4p+4f < y ? 0x1.4p+4f : y;
  shifted = y * 0x1.715476p+0f + magic;
  k = shifted - magic;
  r = (y - k * 0x1.62ep-1f) - k * 0x1.0bfbe8p-15f;
  q = 0x1.6d10fcp-10f;
  q = q * r + 0x1.120b62p-7f;
  q = q * r + 0x1.55551ap-5f;
  q = q * r + 0x1.5554dep-3f;
  q = q * r + 0x1p-1f;
  e_r = (r + 1.0f) + (r * r) * q;
  memcpy(&two_k_bits, &shifted, 4);
  memcpy(&magic_bits, &magic, 4);
  two_k_bits = (two_k_bits - magic_bits + 127u) << 23;
  memcpy(&two_k, &two_k_bits, 4);
  e = e_r * two_k;
  large = 1.0f - 2.0f / (e + 1.0f);
  magnitude = a < 0x1.8p-1f ? small : large;
  memcpy(&magnitude_bits, &magnitude, 4);
  magnitude_bits |= bits & 0x80000000u;
  memcpy(&magnitude, &magnitude_bits, 4);
  return magnitude;
}

static inline float imin_policy_activate(int kind, float x) {
  switch (kind) {
    case 1: return x > 0.0f ? x : 0.0f;
    case 2: return imin_policy_tanh(x);
    case 3: return 1.0f / (1.0f + expf(-x));
    case 4: return log1pf(expf(-fabsf(x))) + (x > 0.0f ? x : 0.0f);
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
