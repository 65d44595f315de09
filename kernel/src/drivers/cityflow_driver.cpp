// The `cityflow` driver: CityFlow's default vehicle model (reference/cityflow-notes.md sections 2.2-2.5), the
// model that generated the paper's LA and Hangzhou expert data. Every bound is taken as CityFlow computes it:
// no-collision speeds under maximum and usual braking, the headway bound, the stop-before-red rule, the turn
// speed cap and the conflict-point rules, combined with min and floored by the maximum deceleration.
#include <algorithm>
#include <cmath>

#include "drivers/drivers.hpp"
#include "step/conflicts.hpp"
#include "step/path_walk.hpp"

namespace kernel {
namespace {

constexpr double kEps = 1e-8;

struct Vehicle {
  const VehicleType& type;
  double speed;
};

// The largest next speed that keeps `gap` >= `target_gap` even if the leader brakes at `leader_decel`. The 2019
// build gives up (-100, brake to rest) as soon as c > 0 and has no second bound (reference/paper-cityflow-notes.md,
// rule 6); 81ee0f4 gives up only when the quadratic has no root and caps the speed by v2.
template <CityflowVersion V>
double no_collision_speed(double leader_speed, double leader_decel, double speed, double decel, double gap, double dt,
                          double target_gap) {
  const double c = speed * dt / 2.0 + target_gap - 0.5 * leader_speed * leader_speed / leader_decel - gap;
  const double a = 0.5 / decel;
  const double b = 0.5 * dt;
  if constexpr (V == CityflowVersion::v2019) {
    if (c > 0.0) return -100.0;
    return 0.5 / a * (std::sqrt(b * b - 4.0 * a * c) - b);
  } else {
    if (b * b < 4.0 * a * c) return -100.0;
    const double v1 = 0.5 / a * (std::sqrt(b * b - 4.0 * a * c) - b);
    const double v2 = 2.0 * leader_speed - leader_decel * dt + 2.0 * (gap - target_gap) / dt;
    return std::min(v1, v2);
  }
}

// The speed that brings the vehicle to rest before `distance` metres, accelerating if there is room.
double stop_before_speed(const Vehicle& me, double distance, double dt) {
  const VehicleType& t = me.type;
  const double next = me.speed + t.usual_accel_mps2 * dt;
  const double brake_after_accel = (me.speed + next) * dt / 2.0 + next * next / t.usual_decel_mps2 / 2.0;
  if (brake_after_accel < distance) return next;
  const double take = 2.0 * distance / (me.speed + kEps) / dt;
  if (take >= 1.0) return me.speed - me.speed / static_cast<int>(take);
  return me.speed - me.speed / take;
}

class CityflowDriver final : public Driver {
 public:
  void decide(const DecideContext& context, std::span<double> next_speed) const override;
};

// Every vehicle's next speed under version V's rules (a compile-time switch, so the current rules pay nothing).
template <CityflowVersion V>
void decide_all(const DecideContext& context, std::span<double> next_speed) {
  const Model& model = context.model;
  const State& state = context.state;
  const Sensed& sensed = context.sensed;
  const double dt = context.interval_s;
  for (std::uint32_t i = 0; i < next_speed.size(); ++i) {
    const Spawn& spawn = model.spawns[state.ordinal()[i]];
    const VehicleType& type = model.vehicle_types[spawn.type];
    const Vehicle me{type, state.speed_mps()[i]};
    const std::uint32_t d = state.drivable()[i];
    const Drivable& on = model.drivables[d];
    const double position = state.position_m(i);
    double v = type.max_speed_mps;
    v = std::min(v, me.speed + type.max_accel_mps2 * dt);
    v = std::min(v, on.max_speed_mps);
    // Car following.
    const std::uint32_t leader = sensed.leader[i];
    if (leader != kNone) {
      const VehicleType& lt = model.type_of(state.ordinal()[leader]);
      const double vl = state.speed_mps()[leader];
      const double gap = sensed.gap_m[i];
      double follow = no_collision_speed<V>(vl, lt.max_decel_mps2, me.speed, type.max_decel_mps2, gap, dt, 0.0);
      const double assume_decel = me.speed > vl ? me.speed - vl : 0.0;
      follow = std::min(follow, no_collision_speed<V>(vl, lt.usual_decel_mps2, me.speed, type.usual_decel_mps2, gap, dt,
                                                      type.min_gap_m));
      // The headway term; the 2019 build assumes the leader slows by half the speed difference, 81ee0f4 speeds up.
      const double assumed_leader = V == CityflowVersion::v2019 ? vl - assume_decel / 2.0 : vl + assume_decel / 2.0;
      follow = std::min(follow, (gap + assumed_leader * dt - me.speed * dt / 2.0) / (type.headway_s + dt / 2.0));
      v = std::min(v, follow);
    }
    // Intersection logic, where sensing found the vehicle near a junction (on a link, or close to the one next).
    if (sensed.near_junction[i] != 0) {
      const std::uint32_t next = sensed.next_drivable[i];
      double limit = type.max_speed_mps;
      if (sensed.holds_at_line[i] != 0) {
        limit = std::min(limit, stop_before_speed(me, on.length_m - position, dt));
      } else {
        // A vehicle that cannot stop for a red line drives on (CityFlow), capped before a turn.
        if (next != kNone && model.is_link(next) && model.drivables[next].turn != spec::TurnKind::go_straight) {
          limit = std::min(limit, type.turn_speed_mps);
        }
        // Conflict points: sensing found where this vehicle must yield, if anywhere.
        if (std::isfinite(sensed.yield_distance_m[i])) {
          limit = std::min(limit, stop_before_speed(me, std::max(0.0, sensed.yield_distance_m[i]), dt));
        }
      }
      v = std::min(v, limit);
    }
    next_speed[i] = std::max(v, me.speed - type.max_decel_mps2 * dt);
    // The paper's environment set the speed of every vehicle it described (those on lanes, already running) to
    // max(CityFlow's next speed, 0) (notes, rule 9), so they never "brake to rest inside the interval": a stop is
    // the trapezoid down to 0. Vehicles on lane links and new ones decided inside the step, unclamped.
    if constexpr (V == CityflowVersion::v2019) {
      if (!model.is_link(d) && state.steps_run()[i] > 0) next_speed[i] = std::max(next_speed[i], 0.0);
    }
  }
}

void CityflowDriver::decide(const DecideContext& context, std::span<double> next_speed) const {
  if (context.model.rules.decide.build_2019_formulas) {
    decide_all<CityflowVersion::v2019>(context, next_speed);
  } else {
    decide_all<CityflowVersion::current>(context, next_speed);
  }
}

}  // namespace

// A namespace-scope instance: built before main, so the first step registers no destructor (which allocates).
const CityflowDriver kCityflowDriver;

const Driver& cityflow_driver() { return kCityflowDriver; }

}  // namespace kernel
