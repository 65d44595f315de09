// The `krauss` drivers: SUMO's Krauss model (its ballistic safe speed, dawdling with sigma) and the original Krauss
// (1998) form the paper's calibration baselines fit. A red light is a standing obstacle at the stop line. The dawdling
// draw is keyed by (seed, vehicle, tick), so it needs no state.
#include <algorithm>
#include <cmath>
#include <limits>

#include "drivers/drivers.hpp"
#include "kernel/random/samplers.hpp"
#include "kernel/random/vehicle_stream.hpp"

namespace kernel {
namespace {

constexpr double kEmergencyDecel = 9.0;  // SUMO's default emergencyDecel, m/s^2

// The original Krauss (1998) safe speed.
double krauss1998_safe_speed(double leader_speed, double gap, double decel, double tau, double dt) {
  if (leader_speed == 0.0 && gap < 0.01) return 0.0;
  if (leader_speed == 0.0 && gap <= decel * dt) return std::min(decel * dt, gap / dt);
  const double tb = tau * decel;
  return -tb + std::sqrt(tb * tb + leader_speed * leader_speed + 2.0 * decel * std::max(0.0, gap));
}

template <bool kOriginal>
class KraussDriver final : public Driver {
 public:
  void decide(const DecideContext& context, std::span<double> next_speed) const override {
    const Model& model = context.model;
    const State& state = context.state;
    const double dt = context.interval_s;
    for (std::uint32_t i = 0; i < next_speed.size(); ++i) {
      const std::uint32_t ordinal = state.ordinal()[i];
      const DriverParams& p = model.driver_params[model.spawns[ordinal].driver_params];
      const double v = state.speed_mps()[i];
      double safe = std::numeric_limits<double>::infinity();
      const std::uint32_t leader = context.sensed.leader[i];
      if (leader != kNone && leader != i) {
        const double gap = context.sensed.gap_m[i] - p.min_gap_m;
        const double vl = state.speed_mps()[leader];
        if constexpr (kOriginal) {
          safe = krauss1998_safe_speed(vl, gap, p.decel_mps2, p.headway_s, dt);
        } else {
          const DriverParams& lp = model.driver_params[model.spawns[state.ordinal()[leader]].driver_params];
          const double leader_decel = std::max(p.decel_mps2, lp.decel_mps2);
          safe = max_safe_stop_speed_ballistic(gap + vl * vl / (2.0 * leader_decel), v, p.decel_mps2,
                                               std::max(p.headway_s, dt));
        }
      }
      const double stop_gap = stop_line_gap(context.sensed, i);
      if (std::isfinite(stop_gap)) {
        safe = std::min(
            safe, kOriginal ? krauss1998_safe_speed(0.0, stop_gap, p.decel_mps2, p.headway_s, dt)
                            : max_safe_stop_speed_ballistic(stop_gap, v, p.decel_mps2, std::max(p.headway_s, dt)));
      }
      const double lane_limit = model.drivables[state.drivable()[i]].max_speed_mps;
      double vmax = std::min({v + p.accel_mps2 * dt, p.max_speed_mps, lane_limit, safe});
      if (p.sigma > 0.0) {
        random::RandomStream stream =
            random::vehicle_stream(model.seed, random::VehiclePurpose::krauss_dawdle, ordinal, state.counters().tick);
        const double eta = random::uniform01(stream);
        if (!kOriginal && vmax < p.accel_mps2) {
          vmax -= p.sigma * vmax * eta * dt;
        } else {
          vmax -= p.sigma * p.accel_mps2 * eta * dt;
        }
      }
      const double vmin = std::max(0.0, v - kEmergencyDecel * dt);
      next_speed[i] = std::max({vmin, vmax, 0.0});
      // A stop line is absolute: if even the slowest speed the interval allows would carry the vehicle past it,
      // it stops inside the interval (a negative decision: braking to rest at its maximum deceleration).
      next_speed[i] = stop_before_stop_line(context.sensed, i, v, next_speed[i], dt);
    }
  }
};

}  // namespace

// Namespace-scope instances: built before main, so the first step registers no destructor (which allocates).
const KraussDriver<false> kKraussDriver;
const KraussDriver<true> kKrauss1998Driver;

const Driver& krauss_driver() { return kKraussDriver; }

const Driver& krauss1998_driver() { return kKrauss1998Driver; }

}  // namespace kernel
