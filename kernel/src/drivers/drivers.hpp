// The driver models' instances, one function each, gathered by driver_for (driver_for.cpp).
#pragma once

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

}  // namespace kernel
