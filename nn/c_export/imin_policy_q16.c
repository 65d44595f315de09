/* The int16 fixed-point kernel of the C header `imin export` writes for a quantized network (Q3.12 activations,
   int32 accumulators, round half up, saturation, activation tables interpolated by one multiply-accumulate), as
   real C99 source: the exporter (apps/imin/formats/c_header_export.cpp) copies the text between the markers into
   every header, with "imin_policy" replaced by the header's prefix and the network's infer function written at
   the infer marker, so that every header carries exactly this code. It is compiled and tested as itself against
   nn/ (tests/nn/c_export_test.cpp on the host; tests/embedded for the Cortex-M4), given the Beta head's softplus
   table of a network: imin_policy_base_softplus (int32_t[256]) and imin_policy_step_softplus (int16_t[256]),
   built from nn/'s table t as base[k] = 256 t[k] + 128, step[k] = t[k + 1] - t[k]. */
#include <stdint.h>
#if defined(__ARM_FEATURE_DSP) || defined(__ARM_FEATURE_SAT)
#include <arm_acle.h>
#endif
#if defined(__ARM_FEATURE_DSP)
#include <string.h>
#endif

/* imin-export: begin */
static inline int16_t imin_policy_interpolate(const int32_t* base, const int16_t* step, int16_t x) {
  const int32_t offset = (int32_t)x + 32768;
  const int32_t k = offset >> 8;
  return (int16_t)((base[k] + step[k] * (offset & 0xFF)) >> 8);
}

static inline void imin_policy_dense(const int16_t* w, const int32_t* b, int inputs, int outputs, int frac,
                                   const int32_t* base, const int16_t* step, int relu, const int16_t* x,
                                   int16_t* y) {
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
    const int32_t s = acc >> frac;
#if defined(__ARM_FEATURE_SAT)
    int16_t v = (int16_t)__ssat(s, 16); /* one SSAT */
#else
    int16_t v = (int16_t)(s > 32767 ? 32767 : (s < -32768 ? -32768 : s));
#endif
    if (base) v = imin_policy_interpolate(base, step, v);
    else if (relu && v < 0) v = 0;
    y[o] = v;
  }
}

/* imin-export: infer */
/* The Beta head's mean in Q1.15 from the two Q3.12 outputs (alpha, beta = 1 + softplus). */
static inline int32_t imin_policy_beta_mean_q15(int16_t z0, int16_t z1) {
  const int32_t alpha = 4096 + imin_policy_interpolate(imin_policy_base_softplus, imin_policy_step_softplus, z0);
  const int32_t beta = 4096 + imin_policy_interpolate(imin_policy_base_softplus, imin_policy_step_softplus, z1);
  return (int32_t)(((int64_t)alpha << 15) / (alpha + beta));
}
/* imin-export: end */
