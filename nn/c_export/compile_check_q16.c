/* Compiles the int16 kernel (imin_policy_q16.c) as itself, C99 with every warning an error, in every build (the
   host's and the embedded cores'), with the softplus tables its Beta mean reads. tests/nn/c_export_test.cpp checks
   what it computes against nn/. */
#include <stdint.h>

static const int32_t imin_policy_base_softplus[256] = {0};
static const int16_t imin_policy_step_softplus[256] = {0};

#include "imin_policy_q16.c"

/* A use of each function, so that every one is compiled. */
int32_t imin_c_export_check_q16(const int16_t* x) {
  const int32_t w[2] = {1 | (2 << 16), 3};
  const int32_t b[2] = {0, 0};
  const int32_t m[2] = {1 << 30, 1 << 30};
  union {
    int32_t align;
    int16_t v[4];
  } in, y;
  in.v[0] = x[0];
  in.v[1] = x[1];
  imin_policy_dense(w, b, m, 42, 2, 2, 1, 0, 0, 12, in.v, y.v);
  return imin_policy_beta_mean_q15(y.v[0], x[1], 12);
}
