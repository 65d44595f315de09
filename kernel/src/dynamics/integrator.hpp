// Integrator: advances every running vehicle's [route distance, speed, acceleration] over one control interval
// with SUNDIALS ARKODE ERKStep (classic RK4, fixed step), through the kernel's own N_Vector over State memory.
// Built once per Simulator; after construction (which takes the allocating first step) it never allocates.
#pragma once

#include <cstdint>
#include <span>

#include "kernel/model.hpp"

namespace kernel {

// The vehicle dynamics of one Model.
class Integrator {
 public:
  // Sets up ERKStep for up to `capacity` vehicles and takes the warm-up step.
  Integrator(const Model& model, std::uint32_t capacity);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Integrates `dynamics` (route_m, speed_mps, accel_mps2 blocks of `capacity` each; the first `count` vehicles
  // used) over one interval from time `t0_s`. `control` per vehicle is the jerk (ideal mode, m/s^3) or the
  // commanded acceleration (lagged mode, m/s^2).
  void advance(std::span<double> dynamics, std::uint32_t count, std::span<const double> control, double t0_s);

  // Right-hand-side evaluations so far (for tests of the integrator's use).
  long rhs_evaluations() const;

  struct Impl;  // SUNDIALS' side; public so the callbacks in integrator.cpp can name it

 private:
  Impl* impl_;
};

}  // namespace kernel
