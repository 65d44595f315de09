// The `idm` driver: the Intelligent Driver Model (Treiber), each vehicle with its own parameters (the builder may
// spread them), integrated over the control interval in four sub-steps against a leader assumed to keep its
// speed, as SUMO does. A red light is a standing leader at the stop line. Optional white acceleration noise is
// drawn from (seed, vehicle, tick).
#include <algorithm>
#include <cmath>

#include "drivers/drivers.hpp"
#include "kernel/random/vehicle_stream.hpp"
#include "kernel/random/samplers.hpp"

namespace kernel {
namespace {

constexpr int kSubsteps = 4;
constexpr double kMinGap = 1e-3;  // metres; IDM's interaction term diverges at zero gap

// IDM acceleration at speed v with a gap `gap` to a leader at speed `leader_speed` (no leader: gap infinite).
double idm_acceleration(const DriverParams& p, double desired, double v, double gap, double leader_speed) {
  const double r = v / desired;
  const double free_term = 1.0 - (p.delta == 4.0 ? (r * r) * (r * r) : std::pow(r, p.delta));
  if (!std::isfinite(gap)) return p.accel_mps2 * free_term;
  const double dv = v - leader_speed;
  const double wanted = p.min_gap_m + std::max(0.0, v * p.headway_s + v * dv / (2.0 * std::sqrt(p.accel_mps2 * p.decel_mps2)));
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
      double v = state.speed_mps()[i];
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
      next_speed[i] = std::max(0.0, v);
    }
  }
};

}  // namespace

// A namespace-scope instance: built before main, so the first step registers no destructor (which allocates).
const IdmDriver kIdmDriver;

const Driver& idm_driver() { return kIdmDriver; }

}  // namespace kernel
