/* The int16 fixed-point kernel of the C header `imin export` writes for a quantized network (nn/mlp.hpp's DenseQ16:
   per-layer formats, int32 accumulators, requantisation by one multiply and one shift, round half up, saturation,
   activation tables interpolated by one multiply-accumulate), as real C99 source: the exporter
   (apps/imin/formats/c_header_export.cpp) copies the text between the markers into every header, with
   "imin_policy" replaced by the header's prefix and the network's infer function written at the infer marker, so
   that every header carries exactly this code. It is compiled and tested as itself against nn/
   (tests/nn/c_export_test.cpp on the host; tests/embedded for the Cortex-M4, M4F, M0+ and RV32 cores), given the
   Beta head's softplus table of a network: imin_policy_base_softplus (int32_t[256]) and imin_policy_step_softplus
   (int16_t[256]), built from nn/'s table t as base[k] = 256 t[k] + 128, step[k] = t[k + 1] - t[k]; tanh's and
   sigmoid's 512-interval Q16 tables t as base[k] = 128 t[k] + 256, step[k] = t[k + 1] - t[k].
   The per-core part is the multiply-accumulate loop: two 16-bit products per SMLAD where the core has the DSP
   extension (Cortex-M4), plain C elsewhere (Cortex-M0+, RISC-V, the host); integer sums without overflow, so every
   core gives the same bits. */
#include <stdint.h>
#if defined(__ARM_FEATURE_DSP) || defined(__ARM_FEATURE_SAT)
#include <arm_acle.h>
#endif
#if defined(__ARM_FEATURE_DSP)
#include <string.h>
#endif

/* imin-export: begin */
/* Linear interpolation in softplus's 256-interval Q3.12 table over [-8, 8) of a Q3.12 input. */
static inline int16_t imin_policy_interpolate(const int32_t* base, const int16_t* step, int16_t x) {
  const int32_t offset = (int32_t)x + 32768;
  const int32_t k = offset >> 8;
  return (int16_t)((base[k] + step[k] * (offset & 0xFF)) >> 8);
}

/* Linear interpolation in a 512-interval Q16 table over [-8, 8) (tanh, sigmoid) of a Q3.12 input, to Q1.14. */
static inline int16_t imin_policy_interpolate_q16(const int32_t* base, const int16_t* step, int16_t x) {
  const int32_t offset = (int32_t)x + 32768;
  const int32_t k = offset >> 7;
  return (int16_t)((base[k] + step[k] * (offset & 0x7F)) >> 9);
}

/* The activation of `v`, whose layer's outputs have `frac` fractional bits: kind 0 identity, 1 relu, 2 a Q16
   table (tanh, sigmoid: Q3.12 in, Q1.14 out), 4 softplus (its Q3.12 table inside [-8, 8), v itself above, 0 below,
   rounded to frac). */
static inline int16_t imin_policy_activate(int kind, const int32_t* base, const int16_t* step, int frac, int16_t v) {
  if (kind == 1) return v < 0 ? (int16_t)0 : v;
  if (kind == 2) return imin_policy_interpolate_q16(base, step, v);
  if (kind == 4) {
    if (frac == 12) return imin_policy_interpolate(base, step, v);
    const int32_t eight = (int32_t)8 << frac;
    const int up = 12 - frac;
    if (v >= eight) return v;
    if (v < -eight) return 0;
    return (int16_t)((imin_policy_interpolate(base, step, (int16_t)((int32_t)v * (1 << up))) + (1 << (up - 1))) >> up);
  }
  return v;
}

/* saturate16(floor((acc x m + 2^(shift - 1)) / 2^shift)) for shift 33..62: the rounding half and the result sit in
   the high word of the 64-bit product (one SMLAL on a Cortex-M4), and floor(floor(p / 2^32) / 2^(shift - 32)) is
   floor(p / 2^shift). */
static inline int16_t imin_policy_requantize(int32_t acc, int32_t m, int shift) {
  const int64_t p = (int64_t)((uint64_t)1 << (shift - 1)) + (int64_t)acc * m;
  const int32_t s = (int32_t)(p >> 32) >> (shift - 32);
#if defined(__ARM_FEATURE_SAT)
  return (int16_t)__ssat(s, 16); /* one SSAT */
#else
  return (int16_t)(s > 32767 ? 32767 : (s < -32768 ? -32768 : s));
#endif
}

/* One dense layer: y = activation(requantize(b + W x)). */
static inline void imin_policy_dense(const int16_t* w, const int32_t* b, const int32_t* m, int shift, int inputs,
                                     int outputs, int kind, const int32_t* base, const int16_t* step, int frac,
                                     const int16_t* x, int16_t* y) {
  for (int o = 0; o < outputs; ++o) {
    int32_t acc = b[o];
    int i = 0;
#if defined(__ARM_FEATURE_DSP)
    /* Two 16-bit products per SMLAD; integer sums without overflow, so the result is the same. */
    for (; i + 1 < inputs; i += 2) {
      int32_t wp, xp;
      memcpy(&wp, w + o * inputs + i, 4);
      memcpy(&xp, x + i, 4);
      acc = __smlad(wp, xp, acc);
    }
#endif
    for (; i < inputs; ++i) acc += (int32_t)w[o * inputs + i] * x[i];
    y[o] = imin_policy_activate(kind, base, step, frac, imin_policy_requantize(acc, m[o], shift));
  }
}

/* imin-export: infer */
/* The Beta head's mean in Q1.15 from the two outputs, which have `frac` (<= 12) fractional bits (the header's
   <PREFIX>_OUTPUT_FRAC_BITS): alpha, beta = 1 + softplus. */
static inline int32_t imin_policy_beta_mean_q15(int16_t z0, int16_t z1, int frac) {
  const int32_t one = (int32_t)1 << frac;
  const int32_t alpha = one + imin_policy_activate(4, imin_policy_base_softplus, imin_policy_step_softplus, frac, z0);
  const int32_t beta = one + imin_policy_activate(4, imin_policy_base_softplus, imin_policy_step_softplus, frac, z1);
  return (int32_t)(((int64_t)alpha << 15) / (alpha + beta));
}
/* imin-export: end */
