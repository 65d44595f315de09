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
#include <string.h>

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

/* The requantisation: t = floor((acc x m + 2^31) / 2^32), then saturate16(floor((t + 2^(shift - 33)) / 2^(shift -
   32))) for shift 33..62; t is SMMULR's result on a Cortex-M4. */
static inline int32_t imin_policy_requantize(int32_t acc, int32_t m, int shift) {
#if defined(__ARM_FEATURE_DSP) && defined(__GNUC__)
  int32_t t;
  __asm__("smmulr %0, %1, %2" : "=r"(t) : "r"(acc), "r"(m));
#else
  const int32_t t = (int32_t)(((int64_t)acc * m + ((int64_t)1 << 31)) >> 32);
#endif
  const int32_t s = (t + ((int32_t)1 << (shift - 33))) >> (shift - 32);
#if defined(__ARM_FEATURE_SAT)
  return __ssat(s, 16); /* one SSAT, with the shift */
#else
  return s > 32767 ? 32767 : (s < -32768 ? -32768 : s);
#endif
}

#if defined(__ARM_FEATURE_DSP) && defined(__GNUC__)
/* A Q16 table's interpolation sum (before its >> 9) straight from the accumulator, for shift <= 46: the offset
   saturate16(pre) + 32768 is usat16(pre + 32768), and the 32768 joins the rounding constant (|t| < 2^30, so the sum
   stays within int32). */
static inline int32_t imin_policy_table_sum(const int32_t* base, const int16_t* step, int32_t acc, int32_t m,
                                            int shift) {
  int32_t t;
  __asm__("smmulr %0, %1, %2" : "=r"(t) : "r"(acc), "r"(m));
  const int32_t offset =
      __usat((t + ((int32_t)1 << (shift - 33)) + ((int32_t)32768 << (shift - 32))) >> (shift - 32), 16);
  const int32_t k = offset >> 7;
  return base[k] + step[k] * (offset & 0x7F);
}
#endif

/* One dense layer: y = activation(requantize(b + W x)). The weights are packed two to a word (w[2j] in the low
   half, w[2j + 1] in the high), each row padded to an even count with a zero weight; `x` is 4-byte aligned (the
   infer function's buffers), and its element past an odd count is multiplied by that zero. */
static inline void imin_policy_dense(const int32_t* w, const int32_t* b, const int32_t* m, int shift, int inputs,
                                     int outputs, int kind, const int32_t* base, const int16_t* step, int frac,
                                     const int16_t* x, int16_t* y) {
  const int pairs = (inputs + 1) / 2;
  int o = 0;
#if defined(__ARM_FEATURE_DSP) && defined(__GNUC__)
  /* Cortex-M4: two outputs a pass; per four inputs one LDRD of x, one of each row and four SMLADs (two 16-bit
     products each; integer sums without overflow, so the result is the same). */
  for (; o + 1 < outputs; o += 2) {
    int32_t acc0 = b[o], acc1 = b[o + 1];
    const int32_t* w0 = w + o * pairs;
    const int32_t* w1 = w0 + pairs;
    const int16_t* xp = x;
    int j = 0;
    for (; j + 1 < pairs; j += 2) {
      int32_t x0, x1, a0, a1, c0, c1;
      __asm__(
          "ldrd %[x0], %[x1], [%[xp]], #8\n\t"
          "ldrd %[a0], %[a1], [%[w0]], #8\n\t"
          "ldrd %[c0], %[c1], [%[w1]], #8\n\t"
          "smlad %[acc0], %[a0], %[x0], %[acc0]\n\t"
          "smlad %[acc1], %[c0], %[x0], %[acc1]\n\t"
          "smlad %[acc0], %[a1], %[x1], %[acc0]\n\t"
          "smlad %[acc1], %[c1], %[x1], %[acc1]"
          : [x0] "=&r"(x0), [x1] "=&r"(x1), [a0] "=&r"(a0), [a1] "=&r"(a1), [c0] "=&r"(c0), [c1] "=&r"(c1),
            [xp] "+r"(xp), [w0] "+r"(w0), [w1] "+r"(w1), [acc0] "+r"(acc0), [acc1] "+r"(acc1)
          :
          : "memory");
    }
    if (j < pairs) {
      int32_t xv;
      memcpy(&xv, xp, 4);
      acc0 = __smlad(*w0, xv, acc0);
      acc1 = __smlad(*w1, xv, acc1);
    }
    if (kind == 2 && shift <= 46) {
      /* Both outputs in one word: y0 low, s1 >> 9 high ((s1 << 7) holds its bits 9..24 there); one PKHBT, one STR. */
      const int32_t y0 = imin_policy_table_sum(base, step, acc0, m[o], shift) >> 9;
      const int32_t s1 = imin_policy_table_sum(base, step, acc1, m[o + 1], shift);
      int32_t both;
      __asm__("pkhbt %0, %1, %2, lsl #7" : "=r"(both) : "r"(y0), "r"(s1));
      memcpy(y + o, &both, 4);
    } else {
      y[o] = imin_policy_activate(kind, base, step, frac, (int16_t)imin_policy_requantize(acc0, m[o], shift));
      y[o + 1] = imin_policy_activate(kind, base, step, frac, (int16_t)imin_policy_requantize(acc1, m[o + 1], shift));
    }
  }
#endif
  for (; o < outputs; ++o) {
    int32_t acc = b[o];
    const int32_t* row = w + o * pairs;
    int j = 0;
    for (; j < inputs / 2; ++j) {
      const int32_t word = row[j];
      acc += ((int32_t)((uint32_t)word << 16) >> 16) * x[2 * j] + (word >> 16) * x[2 * j + 1];
    }
    if (inputs & 1) acc += ((int32_t)((uint32_t)row[j] << 16) >> 16) * x[2 * j];
    y[o] = imin_policy_activate(kind, base, step, frac, (int16_t)imin_policy_requantize(acc, m[o], shift));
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
