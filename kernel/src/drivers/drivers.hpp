// The driver models' instances, one function each, gathered by driver_for (driver_for.cpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "kernel/driver.hpp"

namespace kernel {

// CityFlow's default model.
const Driver& cityflow_driver();
// SUMO's Krauss model (Euler safe speed, dawdling).
const Driver& krauss_driver();
// The original Krauss (1998) safe speed.
const Driver& krauss1998_driver();
// The Intelligent Driver Model, per-vehicle parameters.
const Driver& idm_driver();
// Speeds from a recorded run.
const Driver& replay_driver();
// The learned policy (a network through nn/, its Beta head sampled or averaged).
const Driver& policy_driver();

// Where I must stop, seen as a standing obstacle (a red or blocked stop line, or the point where I yield to a
// conflicting vehicle): the gap to it, or +inf when there is none.
inline double stop_line_gap(const Sensed& sensed, std::uint32_t i) {
  return sensed.stop_distance_m[i] < sensed.yield_distance_m[i] ? sensed.stop_distance_m[i]
                                                                 : sensed.yield_distance_m[i];
}

// SUMO's maximumSafeStopSpeedBallistic, the Krauss safe speed for a trapezoid position update (the kernel's
// ideal dynamics): the largest v1 with tau (v0 + v1) / 2 + v1^2 / (2 decel) <= room, where room is the gap plus
// the leader's braking distance. SUMO's default Euler form would let a vehicle that brakes move farther than it
// planned here, so imin uses the ballistic one.
inline double max_safe_stop_speed_ballistic(double room, double speed, double decel, double tau) {
  if (room <= 0.0) return 0.0;
  const double a = 0.5 / decel;
  const double b = 0.5 * tau;
  const double c = 0.5 * tau * speed - room;
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0) return 0.0;
  return std::max(0.0, (std::sqrt(discriminant) - b) / (2.0 * a));
}

}  // namespace kernel
