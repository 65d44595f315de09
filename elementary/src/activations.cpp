#include "elementary/activations.hpp"

#include <algorithm>
#include <cmath>

namespace elementary {

double tanh(double x) { return x != x ? x : tanh_core(x); }

double sigmoid(double x) { return x != x ? x : sigmoid_core(x); }

double softplus(double x) { return log1p(exp(-std::fabs(x))) + (x > 0.0 ? x : 0.0); }

// The loops below are element by element, so GCC's vectorised copies for AVX-512 and AVX2 (chosen at load time by
// the processor, `target_clones`) compute each element's operations exactly as the plain copy: the same bits on
// every x86-64 processor (DenseProducts-style checks: the suite's goldens and cross.same_bits_*; issue 30).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define IMIN_ELEMENTWISE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define IMIN_ELEMENTWISE_CLONES
#endif

IMIN_ELEMENTWISE_CLONES
void tanh_with_slope(const double* __restrict in, double* __restrict out, double* __restrict slope, std::size_t n) {
  // slope holds the clamped exponent -2|x|, then m = e^(-2|x|) - 1, then the slope itself.
  for (std::size_t i = 0; i < n; ++i) slope[i] = std::max(-2.0 * __builtin_fabs(in[i]), -44.0);
  for (std::size_t i = 0; i < n; ++i) slope[i] = expm1_core(slope[i]);
  for (std::size_t i = 0; i < n; ++i) out[i] = __builtin_copysign(-slope[i] / (2.0 + slope[i]), in[i]);
  for (std::size_t i = 0; i < n; ++i) slope[i] = 1.0 - out[i] * out[i];
}

}  // namespace elementary
