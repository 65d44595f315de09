// Classic RK4 for the ideal dynamics (route' = speed, speed' = acceleration, acceleration' = jerk, the jerk fixed
// over the interval), in one pass over the vehicles. It performs, vehicle by vehicle, exactly the floating-point
// operations ERKStep (SUNDIALS 6.4.1) performs through the kernel's N_Vector: the same stage combinations with the
// same coefficients (h * A[i][j] and h * b[j], zeros included) summed in the same order, the same right-hand side
// and the same v >= 0 clamp after each step, so its results are bit-identical (IdealRk4.*), at a fraction of
// the cost: ERKStep's passes over the vector, resets and copies were almost all of an ideal step's time.
#pragma once

#include <cstdint>

namespace kernel {

// Advances `count` vehicles (route `s`, speed `v`, acceleration `a`; `jerk` per vehicle) by `steps` RK4 steps of
// `step_s` seconds each.
void advance_ideal_rk4(double* s, double* v, double* a, const double* jerk, std::uint32_t count, double step_s,
                       std::uint32_t steps);

}  // namespace kernel
