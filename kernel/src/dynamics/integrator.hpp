// Integrator: advances every running vehicle's [route distance, speed, acceleration] over one control interval
// with classic RK4 at a fixed step: the lagged dynamics through SUNDIALS ARKODE ERKStep, with the kernel's own
// N_Vector over State memory; the ideal dynamics (a cubic in time, which RK4 integrates exactly) in one fused pass
// that does ERKStep's arithmetic operation by operation (ideal_rk4.hpp), bit-identical and several times faster.
// Built once per Simulator; after construction (which takes ERKStep's allocating first step) it never allocates.
#pragma once

#include <cstdint>
#include <span>

#include "kernel/model.hpp"

namespace kernel {

// Which code integrates the ideal dynamics: the fused pass (the default) or ERKStep, as the lagged ones always
// are (for the tests and benchmarks that compare the two).
enum class IdealPath : std::uint8_t { fused, sundials };

// The vehicle dynamics of one Model.
class Integrator {
 public:
  // Sets up ERKStep for up to `capacity` vehicles and takes the warm-up step.
  Integrator(const Model& model, std::uint32_t capacity, IdealPath ideal = IdealPath::fused);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Integrates `dynamics` (route_m, speed_mps, accel_mps2 blocks of `capacity` each; the first `count` vehicles
  // used) over one interval from time `t0_s`. `control` per vehicle is the jerk (ideal mode, m/s^3) or the
  // commanded acceleration (lagged mode, m/s^2).
  void advance(std::span<double> dynamics, std::uint32_t count, std::span<const double> control, double t0_s);

  // ERKStep's right-hand-side evaluations so far (for tests of the integrator's use; the fused path counts none).
  long rhs_evaluations() const;

  struct Impl;  // SUNDIALS' side; public so the callbacks in integrator.cpp can name it

 private:
  Impl* impl_;
};

}  // namespace kernel
