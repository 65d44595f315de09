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

// A stop line is absolute: when `next_speed` would carry vehicle i (at `speed`) past its stop line or yield point
// within the interval `dt` under the trapezoid update, the speed that ends the interval exactly there, or -1
// (brake to rest inside the interval) when even stopping at once would pass it; else `next_speed`.
inline double stop_before_stop_line(const Sensed& sensed, std::uint32_t i, double speed, double next_speed, double dt) {
  const double stop_gap = stop_line_gap(sensed, i);
  if (!std::isfinite(stop_gap) || (speed + next_speed) * dt / 2.0 <= stop_gap) {
    return next_speed;
  }
  if (speed * dt / 2.0 > stop_gap) return -1.0;
  return std::max(0.0, 2.0 * stop_gap / dt - speed);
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

// The distance a vehicle at `speed` covers until it stands when it brakes by `decel` in every step of `tau`, under
// the kernel's trapezoid update (speeds v, v - d tau, ..., r, 0 with r < d tau; the last step, from r to rest,
// still moves tau r / 2, more than r^2 / (2 d)): tau ((n + 1/2) v - n (n + 1) d tau / 2), n = floor(v / (d tau)).
// It is at least v^2 / (2 d), by at most d tau^2 / 8.
inline double trapezoid_stopping_distance(double speed, double decel, double tau) {
  if (!(speed > 0.0)) return 0.0;
  const double step = decel * tau;
  const double n = std::floor(speed / step);
  return tau * ((n + 0.5) * speed - n * (n + 1.0) * step / 2.0);
}

// The largest v1 >= 0 with tau (v0 + v1) / 2 + trapezoid_stopping_distance(v1) <= room, 0 if there is none: a
// speed from which the vehicle can still stop within `room` braking by `decel` per step, the discrete counterpart
// of max_safe_stop_speed_ballistic. If the room is at least trapezoid_stopping_distance(v0), the result is at
// least max(0, v0 - decel tau), so a vehicle that kept the bound last step never has to brake harder than
// `decel` to keep it now (docs/KERNEL.md, the IDM expert). On the piece n d tau <= v1 < (n + 1) d tau the left
// side is linear in v1, which gives v1 in closed form.
inline double max_safe_speed_trapezoid(double room, double speed, double decel, double tau) {
  const double spare = room - 0.5 * tau * speed;  // after the current speed's half of this step's move
  if (!(spare > 0.0)) return 0.0;
  const double step = decel * tau;
  const double pieces = 2.0 * spare / (tau * step);  // the piece n has n (n + 1) <= pieces
  double n = std::floor((std::sqrt(1.0 + 4.0 * pieces) - 1.0) / 2.0);
  while (n > 0.0 && n * (n + 1.0) > pieces) n -= 1.0;  // round-off of the square root
  while ((n + 1.0) * (n + 2.0) <= pieces) n += 1.0;
  return (spare + tau * step * n * (n + 1.0) / 2.0) / (tau * (n + 1.0));
}

}  // namespace kernel
