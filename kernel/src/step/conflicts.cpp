#include "step/conflicts.hpp"

#include <cmath>

namespace kernel {
namespace {

struct Vehicle {
  const VehicleType& type;
  double speed;
};

double min_brake_distance(const Vehicle& me) { return min_brake_distance_m(me.type, me.speed); }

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

bool can_pass(const Model& model, const State& state, const CrossNotices& notices, std::uint32_t i,
              std::uint32_t cross_index, std::uint32_t link, double to_link_start, double dt) {
  const Cross& cross = model.crosses[cross_index];
  const std::uint32_t side = cross.link[0] == link ? 0u : 1u;
  const std::uint32_t foe = notices.vehicle[2 * cross_index + (1 - side)];
  if (foe == kNone) return true;
  const Drivable& mine = model.drivables[link];
  const Drivable& theirs = model.drivables[cross.link[1 - side]];
  const auto t1 = static_cast<int>(mine.turn);
  const auto t2 = static_cast<int>(theirs.turn);
  const double d1 = cross.distance_m[side] - to_link_start;
  const double d2 = notices.distance_m[2 * cross_index + (1 - side)];
  const Vehicle me{model.type_of(state.ordinal()[i]), state.speed_mps()[i]};
  const Vehicle other{model.type_of(state.ordinal()[foe]), state.speed_mps()[foe]};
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

}  // namespace

double min_brake_distance_m(const VehicleType& type, double speed_mps) {
  return 0.5 * speed_mps * speed_mps / type.max_decel_mps2;
}

bool find_yield_point(const Model& model, const State& state, const CrossNotices& notices, std::uint32_t i,
                      std::uint32_t link, double to_link_start_m, double interval_s, double* distance_m,
                      std::uint32_t* foe) {
  const Drivable& l = model.drivables[link];
  const VehicleType& type = model.type_of(state.ordinal()[i]);
  for (std::uint32_t k = 0; k < l.cross_count; ++k) {
    const std::uint32_t cross = model.link_crosses[l.first_cross + k];
    const Cross& c = model.crosses[cross];
    const std::uint32_t side = c.link[0] == link ? 0u : 1u;
    if (c.distance_m[side] < to_link_start_m) continue;
    if (!can_pass(model, state, notices, i, cross, link, to_link_start_m, interval_s)) {
      *distance_m = c.distance_m[side] - to_link_start_m - type.yield_distance_m;
      *foe = notices.vehicle[2 * cross + (1 - side)];
      return true;
    }
  }
  return false;
}

}  // namespace kernel
