/* Compiles the float32 kernel (imin_policy_f32.c) as itself, C99 with every warning an error, in every build (the
   host's and the Cortex-M4's). tests/nn/c_export_test.cpp checks what it computes against nn/. */
#include "imin_policy_f32.c"

/* A use of each function, so that every one is compiled. */
float imin_c_export_check_f32(const float* x) {
  const float w[2] = {1.0f, 2.0f}, b[1] = {0.0f};
  float y[1];
  imin_policy_dense(w, b, 2, 1, 2, x, y);
  return y[0] + imin_policy_tanh(x[0]) + imin_policy_activate(3, x[1]) + imin_policy_activate(4, x[0]);
}
