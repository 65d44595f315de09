// DriverKind and DriverParams: which driver model decides the vehicles' speeds, and one vehicle's parameters for
// it. Kept apart from the drivers themselves so that the Model can be described without their code.
#pragma once

#include <cstdint>

namespace kernel {

// The driver models of DESIGN.md section 3.
enum class DriverKind : std::uint8_t { cityflow, krauss, krauss1998, idm, replay, policy };

// Which CityFlow the `cityflow` driver and CityFlow scenarios follow: the public CityFlow (commit 81ee0f4) or the
// pre-release build of 2019 that made the paper's LA 1x4 and Hangzhou data (reference/paper-cityflow-notes.md). It
// decides the random draw order and the lane paths (build phase) and the entry test, a new vehicle's first leader
// and two car-following terms (run phase).
enum class CityflowVersion : std::uint8_t { current, v2019 };

// One vehicle's driver parameters, SI units. Every driver reads the fields it needs; the builder fills them from
// the vehicle type (and, for IDM with a spread, from a per-vehicle draw).
struct DriverParams {
  double max_speed_mps = 16.67;   // desired speed: Krauss vmax, IDM v0
  double accel_mps2 = 2.0;        // Krauss accel, IDM a
  double decel_mps2 = 4.5;        // Krauss decel, IDM b (comfortable braking)
  double headway_s = 1.0;         // Krauss tau, IDM T
  double min_gap_m = 2.5;         // Krauss minGap, IDM s0
  double sigma = 0.0;             // Krauss driver imperfection in [0, 1]
  double delta = 4.0;             // IDM acceleration exponent
  double accel_noise_mps2 = 0.0;  // standard deviation of a white acceleration noise added to IDM decisions
};

}  // namespace kernel
