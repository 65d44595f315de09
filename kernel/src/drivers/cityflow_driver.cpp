// The `cityflow` driver: CityFlow's default vehicle model (reference/cityflow-notes.md sections 2.2-2.5), the
// model that generated the paper's LA and Hangzhou expert data. Every bound is taken as CityFlow computes it:
// no-collision speeds under maximum and usual braking, the headway bound, the stop-before-red rule, the turn
// speed cap and the conflict-point rules, combined with min and floored by the maximum deceleration.
#include <algorithm>
#include <cmath>

#include "drivers/drivers.hpp"
#include "step/path_walk.hpp"

namespace kernel {
namespace {

constexpr double kEps = 1e-8;

struct Vehicle {
  const VehicleType& type;
  double speed;
};

// The largest next speed that keeps `gap` >= `target_gap` even if the leader brakes at `leader_decel`.
double no_collision_speed(double leader_speed, double leader_decel, double speed, double decel, double gap,
                          double dt, double target_gap) {
  const double c = speed * dt / 2.0 + target_gap - 0.5 * leader_speed * leader_speed / leader_decel - gap;
  const double a = 0.5 / decel;
  const double b = 0.5 * dt;
  if (b * b < 4.0 * a * c) return -100.0;
  const double v1 = 0.5 / a * (std::sqrt(b * b - 4.0 * a * c) - b);
  const double v2 = 2.0 * leader_speed - leader_decel * dt + 2.0 * (gap - target_gap) / dt;
  return std::min(v1, v2);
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

double min_brake_distance(const Vehicle& me) { return 0.5 * me.speed * me.speed / me.type.max_decel_mps2; }

double distance_until_speed(const Vehicle& me, double speed, double acc, double dt) {
  if (speed <= me.speed) return 0.0;
  const int steps = static_cast<int>(std::floor((speed - me.speed) / acc / dt));
  const double reached = me.speed + steps * acc / dt;
  const double distance = (me.speed + reached) * (steps * dt) / 2.0;
  return distance + (reached < speed ? (reached + speed) * dt / 2.0 : 0.0);
}

// Steps needed to cover `distance` (CityFlow's estimate, including its use of speed over one step).
int reach_steps(const Vehicle& me, double distance, double target_speed, double acc, double dt) {
  if (distance <= 0.0) return 0;
  if (me.speed > target_speed) return static_cast<int>(std::ceil(distance / me.speed));
  const double until = distance_until_speed(me, target_speed, acc, dt);
  if (until > distance) {
    return static_cast<int>(std::ceil((std::sqrt(me.speed * me.speed + 2.0 * acc * distance) - me.speed) / acc / dt));
  }
  return static_cast<int>(std::ceil((target_speed - me.speed) / acc / dt) +
                          std::ceil((distance - until) / target_speed / dt));
}

int reach_steps_on_link(const Vehicle& me, double distance, const Drivable& link, double dt) {
  const bool turn = link.turn != spec::TurnKind::go_straight;
  return reach_steps(me, distance, turn ? me.type.turn_speed_mps : me.type.max_speed_mps,
                     me.type.usual_accel_mps2, dt);
}

bool can_yield(const Vehicle& me, double distance) {
  return (distance > 0.0 && min_brake_distance(me) < distance - me.type.yield_distance_m) ||
         (distance < 0.0 && distance + me.type.length_m < 0.0);
}

class CityflowDriver final : public Driver {
 public:
  void decide(const DecideContext& context, std::span<double> next_speed,
              std::span<std::uint32_t> blocker) const override;

 private:
  static bool can_pass(const DecideContext& context, std::uint32_t i, std::uint32_t cross, std::uint32_t link,
                       double to_link_start);
};

bool CityflowDriver::can_pass(const DecideContext& context, std::uint32_t i, std::uint32_t cross_index,
                              std::uint32_t link, double to_link_start) {
  const Model& model = context.model;
  const State& state = context.state;
  const double dt = context.interval_s;
  const Cross& cross = model.crosses[cross_index];
  const std::uint32_t side = cross.link[0] == link ? 0u : 1u;
  const std::uint32_t foe = context.sensed.cross_vehicle[2 * cross_index + (1 - side)];
  if (foe == kNone) return true;
  const Drivable& mine = model.drivables[link];
  const Drivable& theirs = model.drivables[cross.link[1 - side]];
  const auto t1 = static_cast<int>(mine.turn);
  const auto t2 = static_cast<int>(theirs.turn);
  const double d1 = cross.distance_m[side] - to_link_start;
  const double d2 = context.sensed.cross_distance_m[2 * cross_index + (1 - side)];
  const Vehicle me{model.vehicle_types[model.spawns[state.ordinal()[i]].type], state.speed_mps()[i]};
  const Vehicle other{model.vehicle_types[model.spawns[state.ordinal()[foe]].type], state.speed_mps()[foe]};
  if (!can_yield(me, d1)) return true;
  int yield = can_yield(other, d2) ? 0 : 1;
  if (yield == 0) {
    if (t1 > t2) {
      yield = -1;
    } else if (t1 < t2) {
      if (d2 > 0.0) {
        if (reach_steps_on_link(other, d2, theirs, dt) > reach_steps_on_link(me, d1, mine, dt)) yield = -1;
      } else if (d2 + other.type.length_m < 0.0) {
        yield = -1;
      }
      if (yield == 0) yield = 1;
    } else if (d2 > 0.0) {
      const int foe_steps = reach_steps_on_link(other, d2, theirs, dt);
      const int my_steps = reach_steps_on_link(me, d1, mine, dt);
      if (foe_steps > my_steps) {
        yield = -1;
      } else if (foe_steps < my_steps) {
        yield = 1;
      } else {
        const std::int64_t my_entry = state.link_entry_tick()[i];
        const std::int64_t foe_entry = state.link_entry_tick()[foe];
        if (my_entry == foe_entry) {
          if (d1 == d2) {
            yield = model.spawns[state.ordinal()[i]].priority > model.spawns[state.ordinal()[foe]].priority ? -1 : 1;
          } else {
            yield = d1 < d2 ? -1 : 1;
          }
        } else {
          yield = my_entry < foe_entry ? -1 : 1;
        }
      }
    } else {
      yield = d2 + other.type.length_m < 0.0 ? -1 : 1;
    }
  }
  if (yield == 1) {
    // A cycle of vehicles each yielding to the next is a deadlock: then this one goes.
    std::uint32_t fast = foe;
    std::uint32_t slow = foe;
    while (fast != kNone && state.blocker()[fast] != kNone) {
      slow = state.blocker()[slow];
      fast = state.blocker()[state.blocker()[fast]];
      if (slow == fast) {
        yield = -1;
        break;
      }
    }
  }
  return yield == -1;
}

void CityflowDriver::decide(const DecideContext& context, std::span<double> next_speed,
                            std::span<std::uint32_t> blocker) const {
  const Model& model = context.model;
  const State& state = context.state;
  const Sensed& sensed = context.sensed;
  const double dt = context.interval_s;
  for (std::uint32_t i = 0; i < next_speed.size(); ++i) {
    blocker[i] = kNone;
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
      const VehicleType& lt = model.vehicle_types[model.spawns[state.ordinal()[leader]].type];
      const double vl = state.speed_mps()[leader];
      const double gap = sensed.gap_m[i];
      double follow = no_collision_speed(vl, lt.max_decel_mps2, me.speed, type.max_decel_mps2, gap, dt, 0.0);
      const double assume_decel = me.speed > vl ? me.speed - vl : 0.0;
      follow = std::min(follow, no_collision_speed(vl, lt.usual_decel_mps2, me.speed, type.usual_decel_mps2, gap,
                                                   dt, type.min_gap_m));
      follow = std::min(follow, (gap + (vl + assume_decel / 2.0) * dt - me.speed * dt / 2.0) /
                                    (type.headway_s + dt / 2.0));
      v = std::min(v, follow);
    }
    // Intersection logic: on a link, or on a lane within the approach distance of the link it takes next.
    const std::uint32_t next = sensed.next_drivable[i];
    const bool on_link = model.is_link(d);
    const double approach = type.max_speed_mps * type.max_speed_mps / type.usual_decel_mps2 / 2.0 +
                            type.max_speed_mps * dt * 2.0;
    const bool next_is_link = next != kNone && model.is_link(next);
    if (on_link || (next_is_link && on.length_m - position <= approach)) {
      double limit = type.max_speed_mps;
      bool stopped = false;
      std::uint32_t link = kNone;
      if (next_is_link) {
        link = next;
        const double to_end = on.length_m - position;
        if (std::isfinite(sensed.stop_distance_m[i]) && min_brake_distance(me) <= to_end) {
          limit = std::min(limit, stop_before_speed(me, to_end, dt));
          stopped = true;  // CityFlow returns here; a vehicle that cannot stop drives on
        } else if (model.drivables[next].turn != spec::TurnKind::go_straight) {
          limit = std::min(limit, type.turn_speed_mps);
        }
      }
      if (!stopped) {
        if (link == kNone && on_link) link = d;
        if (link != kNone) {
          const Drivable& l = model.drivables[link];
          const double to_link_start = on_link ? position : -(on.length_m - position);
          for (std::uint32_t k = 0; k < l.cross_count; ++k) {
            const std::uint32_t cross = model.link_crosses[l.first_cross + k];
            const double along = model.crosses[cross].distance_m[model.crosses[cross].link[0] == link ? 0 : 1];
            if (along < to_link_start) continue;
            if (!can_pass(context, i, cross, link, to_link_start)) {
              const double room = std::max(0.0, along - to_link_start - type.yield_distance_m);
              limit = std::min(limit, stop_before_speed(me, room, dt));
              const std::uint32_t side = model.crosses[cross].link[0] == link ? 1u : 0u;
              blocker[i] = sensed.cross_vehicle[2 * cross + side];
              break;
            }
          }
        }
      }
      v = std::min(v, limit);
    }
    next_speed[i] = std::max(v, me.speed - type.max_decel_mps2 * dt);
  }
}

}  // namespace

const Driver& cityflow_driver() {
  static const CityflowDriver driver;
  return driver;
}

}  // namespace kernel
