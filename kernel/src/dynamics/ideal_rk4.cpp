#include "dynamics/ideal_rk4.hpp"

namespace kernel {

void advance_ideal_rk4(double* s, double* v, double* a, const double* jerk, std::uint32_t count, double step_s,
                       std::uint32_t steps) {
  const double h = step_s;
  // ERKStep's coefficients: stage i combines h * A[i][j] F[j] (j < i) and then 1 * y_n; the solution combines
  // h * b[j] F[j] and then 1 * y_n (arkode_erkstep.c, erkStep_TakeStep and erkStep_ComputeSolutions), each a
  // left-to-right sum in the kernel's N_VLinearCombination.
  const double c10 = h * 0.5;
  const double c20 = h * 0.0, c21 = h * 0.5;
  const double c30 = h * 0.0, c31 = h * 0.0, c32 = h * 1.0;
  const double b0 = h * (1.0 / 6.0), b1 = h * (1.0 / 3.0), b2 = h * (1.0 / 3.0), b3 = h * (1.0 / 6.0);
  for (std::uint32_t k = 0; k < steps; ++k) {
    for (std::uint32_t i = 0; i < count; ++i) {
      const double s0 = s[i], v0 = v[i], a0 = a[i], u = jerk[i];
      // F0 = f(y_n): (v, a, jerk).
      const double f0s = v0, f0v = a0, f0a = u;
      // Stage 1.
      const double y1v = c10 * f0v + 1.0 * v0;
      const double y1a = c10 * f0a + 1.0 * a0;
      const double f1s = y1v, f1v = y1a, f1a = u;
      // Stage 2.
      const double y2v = c20 * f0v + c21 * f1v + 1.0 * v0;
      const double y2a = c20 * f0a + c21 * f1a + 1.0 * a0;
      const double f2s = y2v, f2v = y2a, f2a = u;
      // Stage 3.
      const double y3v = c30 * f0v + c31 * f1v + c32 * f2v + 1.0 * v0;
      const double y3a = c30 * f0a + c31 * f1a + c32 * f2a + 1.0 * a0;
      const double f3s = y3v, f3v = y3a, f3a = u;
      // The solution, then the post-step clamp.
      s[i] = b0 * f0s + b1 * f1s + b2 * f2s + b3 * f3s + 1.0 * s0;
      const double vn = b0 * f0v + b1 * f1v + b2 * f2v + b3 * f3v + 1.0 * v0;
      v[i] = vn < 0.0 ? 0.0 : vn;
      a[i] = b0 * f0a + b1 * f1a + b2 * f2a + b3 * f3a + 1.0 * a0;
    }
  }
}

}  // namespace kernel
