// The `idm` driver: the Intelligent Driver Model (Treiber), each vehicle with its own parameters (the builder may
// spread them), integrated over the control interval in four sub-steps against a leader assumed to keep its
// speed, as SUMO does. A red light is a standing leader at the stop line. Optional white acceleration noise is
// drawn from (seed, vehicle, tick).
//
// IDM alone is not collision-free in discrete time: the leader is assumed to keep its speed while it brakes, and
// noise and parameter spread add to it (the ring's expert needed about 500 interventions of the collision guard in
// 300 s). As SUMO bounds every model by a safe speed, the decision is bounded, so that the expert is collision-free
// by construction, for every seed and density: it brakes at most at the emergency deceleration d (SUMO's
// passenger default, 9 m/s^2), and it never exceeds the speed from which it could still stop behind its leader's
// own stopping point, both braking by d per step under the kernel's trapezoid update (max_safe_speed_trapezoid).
// That bound holds at the next step whenever it held at this one (a vehicle that braked by d keeps its stopping
// point), so no vehicle ever needs more than d and no follower is ever surprised. The first version used the
// continuous stopping distance v^2 / (2 d), which a trapezoid step from a speed below d tau to rest overshoots:
// in stop-and-go waves the bound then asked for more than d, the follower's assumption broke, and seeds 3, 4,
// 10, 13, 18, 19 and 42 of the main job's ring needed 20 to 98 interventions.
#include <algorithm>
#include <cmath>

#include "drivers/drivers.hpp"
#include "elementary/exponential.hpp"
#include "kernel/random/samplers.hpp"
#include "kernel/random/vehicle_stream.hpp"

namespace kernel {
namespace {

constexpr int kSubsteps = 4;
constexpr double kEmergencyDecel = 9.0;  // m/s^2
constexpr double kMinGap = 1e-3;         // metres; IDM's interaction term diverges at zero gap

// IDM acceleration at speed v with a gap `gap` to a leader at speed `leader_speed` (no leader: gap infinite).
double idm_acceleration(const DriverParams& p, double desired, double v, double gap, double leader_speed) {
  const double r = v / desired;
  const double free_term = 1.0 - (p.delta == 4.0 ? (r * r) * (r * r) : elementary::pow(r, p.delta));
  if (!std::isfinite(gap)) return p.accel_mps2 * free_term;
  const double dv = v - leader_speed;
  const double wanted =
      p.min_gap_m + std::max(0.0, v * p.headway_s + v * dv / (2.0 * std::sqrt(p.accel_mps2 * p.decel_mps2)));
  const double ratio = wanted / std::max(gap, kMinGap);
  return p.accel_mps2 * (free_term - ratio * ratio);
}

class IdmDriver final : public Driver {
 public:
  void decide(const DecideContext& context, std::span<double> next_speed) const override {
    const Model& model = context.model;
    const State& state = context.state;
    const double dt = context.interval_s;
    const double h = dt / kSubsteps;
    for (std::uint32_t i = 0; i < next_speed.size(); ++i) {
      const std::uint32_t ordinal = state.ordinal()[i];
      const DriverParams& p = model.driver_params[model.spawns[ordinal].driver_params];
      const double desired = std::min(p.max_speed_mps, model.drivables[state.drivable()[i]].max_speed_mps);
      const double v0 = state.speed_mps()[i];
      double v = v0;
      const std::uint32_t leader = context.sensed.leader[i];
      const bool has_leader = leader != kNone && leader != i;
      double gap = has_leader ? context.sensed.gap_m[i] : HUGE_VAL;
      const double leader_speed = has_leader ? state.speed_mps()[leader] : 0.0;
      double stop_gap = stop_line_gap(context.sensed, i);
      double noise = 0.0;
      if (p.accel_noise_mps2 > 0.0) {
        random::RandomStream stream =
            random::vehicle_stream(model.seed, random::VehiclePurpose::idm_noise, ordinal, state.counters().tick);
        noise = p.accel_noise_mps2 * random::standard_normal(stream);
      }
      for (int k = 0; k < kSubsteps; ++k) {
        double acc = idm_acceleration(p, desired, v, gap, leader_speed);
        if (std::isfinite(stop_gap)) acc = std::min(acc, idm_acceleration(p, desired, v, stop_gap, 0.0));
        acc = std::max(acc + noise, -v / h);  // never backwards
        const double next = v + acc * h;
        const double moved = (v + next) * h / 2.0;
        gap -= moved - leader_speed * h;
        stop_gap -= moved;
        v = next;
      }
      // Brake no harder than the emergency deceleration; keep to the speed from which it could still stop.
      double decided = std::max({0.0, v, v0 - kEmergencyDecel * dt});
      double safe = HUGE_VAL;
      const double gap0 = has_leader ? context.sensed.gap_m[i] : HUGE_VAL;
      if (std::isfinite(gap0)) {
        safe = max_safe_speed_trapezoid(gap0 + trapezoid_stopping_distance(leader_speed, kEmergencyDecel, dt), v0,
                                        kEmergencyDecel, dt);
      }
      const double stop0 = stop_line_gap(context.sensed, i);
      if (std::isfinite(stop0)) safe = std::min(safe, max_safe_speed_trapezoid(stop0, v0, kEmergencyDecel, dt));
      decided = std::min(decided, safe);
      next_speed[i] = decided;
    }
  }
};

}  // namespace

// A namespace-scope instance: built before main, so the first step registers no destructor (which allocates).
const IdmDriver kIdmDriver;

const Driver& idm_driver() { return kIdmDriver; }

}  // namespace kernel
