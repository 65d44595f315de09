/* Compiles the int16 kernel (imin_policy_q16.c) as itself, C99 with every warning an error, in every build (the
   host's and the embedded cores'), with the softplus tables its Beta mean reads. tests/nn/c_export_test.cpp checks
   what it computes against nn/. */
#include <stdint.h>

static const int32_t imin_policy_base_softplus[256] = {0};
static const int16_t imin_policy_step_softplus[256] = {0};

#include "imin_policy_q16.c"

/* A use of each function, so that every one is compiled. */
int32_t imin_c_export_check_q16(const int16_t* x) {
  const int16_t w[2] = {1, 2};
  const int32_t b[1] = {0};
  const int32_t m[1] = {1 << 30};
  int16_t y[1];
  imin_policy_dense(w, b, m, 42, 2, 1, 1, 0, 0, 12, x, y);
  return imin_policy_beta_mean_q15(y[0], x[1], 12);
}
