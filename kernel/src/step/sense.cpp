// Stage 2, sense: for every running vehicle, from the state as the previous step committed it, the leader along
// its path and the gap to it, its next drivable, whether its next movement is green, where it must stop, and
// (for CityFlow's conflict rules) which vehicle is nearest to each conflict point of each lane link.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/simulator.hpp"
#include "step/conflicts.hpp"
#include "step/path_walk.hpp"

namespace kernel {

void Simulator::sense(State& state) {
  const std::uint32_t n = state.counters().running;
  const double dt = static_cast<double>(model_.interval_ms) / 1000.0;
  sense_order_.clear();
  for (std::uint32_t d = 0; d < model_.drivables.size(); ++d) {
    for (std::uint32_t i = state.head()[d]; i != kNone; i = state.behind()[i]) {
      sense_order_.push_back(i);
      const std::uint32_t path = state.path()[i];
      const std::uint32_t cursor = state.cursor()[i];
      next_drivable_[i] = drivable_after(model_, path, cursor, 1);
      const std::uint32_t ahead = state.ahead()[i];
      if (ahead != kNone) {
        leader_[i] = ahead;
        gap_[i] = state.position_m(ahead) - vehicle_length_m(model_, state, ahead) - state.position_m(i);
        continue;
      }
      look_ahead(state, i, d);
    }
  }
  if (model_.rules.sense.paper_leaders) {
    // The 2019 rules find vehicles by spawn ordinal (here and in the yield search below).
    for (std::uint32_t i = 0; i < n; ++i) dense_of_ordinal_[state.ordinal()[i]] = i;
    std::copy(leader_.begin(), leader_.begin() + n, guard_leader_.begin());
    std::copy(gap_.begin(), gap_.begin() + n, guard_gap_.begin());
    apply_2019_leaders(state);
  }
  // Signals, stop lines, and CityFlow's "intersection related": on a lane link, or on a lane within the approach
  // distance (braking reach at usual deceleration plus two intervals at maximum speed) of the link it takes next.
  const std::uint32_t* phase = state.phase().data();
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t next = next_drivable_[i];
    const double to_end = model_.drivables[state.drivable()[i]].length_m - state.position_m(i);
    stop_distance_[i] = std::numeric_limits<double>::infinity();
    green_[i] = 1;
    holds_at_line_[i] = 0;
    near_junction_[i] = model_.is_link(state.drivable()[i]) ? 1 : 0;
    if (next == kNone || !model_.is_link(next)) continue;
    const VehicleType& type = model_.type_of(state.ordinal()[i]);
    const double approach =
        type.max_speed_mps * type.max_speed_mps / type.usual_decel_mps2 / 2.0 + type.max_speed_mps * dt * 2.0;
    near_junction_[i] = to_end <= approach ? 1 : 0;
    const bool green = link_is_green(model_, phase, next);
    green_[i] = green ? 1 : 0;
    // CityFlow also holds a vehicle at the stop line when the exit lane's last vehicle has not cleared room for
    // it and is slower than 2 m/s.
    bool can_enter = true;
    const std::uint32_t last = state.tail()[model_.drivables[next].end_lane];
    if (last != kNone) {
      can_enter = state.position_m(last) > vehicle_length_m(model_, state, last) + vehicle_length_m(model_, state, i) ||
                  state.speed_mps()[last] >= 2.0;
    }
    if (!green || !can_enter) {
      stop_distance_[i] = to_end;
      // It stops there if it can; one that cannot brake in time drives on (CityFlow).
      holds_at_line_[i] = near_junction_[i] != 0 && min_brake_distance_m(type, state.speed_mps()[i]) <= to_end ? 1 : 0;
    }
  }
  find_yield_points(state);
}

void Simulator::look_ahead(const State& state, std::uint32_t i, std::uint32_t d) {
  const double dt = static_cast<double>(model_.interval_ms) / 1000.0;
  const std::uint32_t path = state.path()[i];
  const std::uint32_t cursor = state.cursor()[i];
  // CityFlow's look-ahead: along the planned drivables, up to the vehicle's braking reach; on a lane link,
  // the nearest last vehicle of every link leaving the same lane, since links overlap.
  leader_[i] = kNone;
  const VehicleType& type = model_.type_of(state.ordinal()[i]);
  const double reach =
      type.max_speed_mps * type.max_speed_mps / type.usual_decel_mps2 / 2.0 + type.max_speed_mps * dt * 2.0;
  double distance = model_.drivables[d].length_m - state.position_m(i);
  for (std::uint32_t k = 1;; ++k) {
    const std::uint32_t next = drivable_after(model_, path, cursor, k);
    if (next == kNone) break;
    if (model_.is_link(next)) {
      const Drivable& from = model_.drivables[model_.drivables[next].start_lane];
      for (std::uint32_t j = 0; j < from.out_link_count; ++j) {
        const std::uint32_t last = state.tail()[model_.out_links[from.first_out_link + j]];
        if (last == kNone) continue;
        const double candidate = distance + state.position_m(last) - vehicle_length_m(model_, state, last);
        if (leader_[i] == kNone || candidate < gap_[i]) {
          leader_[i] = last;
          gap_[i] = candidate;
        }
      }
      if (leader_[i] != kNone) break;
    } else if (const std::uint32_t last = state.tail()[next]; last != kNone) {
      leader_[i] = last;
      gap_[i] = distance + state.position_m(last) - vehicle_length_m(model_, state, last);
      break;
    }
    distance += model_.drivables[next].length_m;
    if (distance > reach) break;
  }
}

void Simulator::apply_2019_leaders(const State& state) {
  // How the 2019 build and the paper's environment chose leaders, as measured on that build (docs/LA_FLOOR.md).
  // A vehicle follows the leader it holds with the gap leader distance - leader length - own distance, each on
  // whatever drivable it is now. After each step every vehicle holds the one ahead on its drivable (sensing already
  // follows that one, with the same gap) and the front one none; between steps the environment read every next
  // speed, which makes a vehicle holding none search past its own drivable and hold what it finds. Vehicles on
  // lanes drove at that read (the search's own gap, as sensing has it); a vehicle on a lane link decided inside the
  // step, following what the read made it hold with the holding gap. A new vehicle holds the lane's last vehicle of
  // the moment it was created, or, if none, searches past its own lane.
  const std::uint32_t n = state.counters().running;
  const auto hold = [&](std::uint32_t i, std::uint32_t j) {
    leader_[i] = j;
    gap_[i] = state.position_m(j) - vehicle_length_m(model_, state, j) - state.position_m(i);
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t ordinal = state.ordinal()[i];
    if (model_.spawns[ordinal].placed) continue;
    const std::uint32_t d = state.drivable()[i];
    if (state.steps_run()[i] == 0) {
      const std::uint32_t first = state.first_leader()[ordinal];
      if (first != kNone && state.status()[first] == VehicleStatus::running) {
        hold(i, dense_of_ordinal_[first]);
      } else if (state.ahead()[i] != kNone) {
        look_ahead(state, i, d);  // it does not see its own lane
      }
      continue;
    }
    if (model_.is_link(d) && state.ahead()[i] == kNone && leader_[i] != kNone) hold(i, leader_[i]);
  }
}

void Simulator::find_yield_points(State& state) {
  const std::uint32_t n = state.counters().running;
  const double dt = static_cast<double>(model_.interval_ms) / 1000.0;
  std::fill(yield_distance_.begin(), yield_distance_.begin() + n, std::numeric_limits<double>::infinity());
  std::fill(new_blocker_.begin(), new_blocker_.begin() + n, kNone);
  if (model_.crosses.empty()) return;
  notify_crosses(state);
  const CrossNotices notices{cross_vehicle_, cross_distance_};
  // The paper's environment set the speed of every vehicle on a lane from CityFlow's next speed read between two
  // steps, so those vehicles decided with the conflict-point notifications of the step before (vehicles on lane
  // links and vehicles just entered decided inside the step, with the current ones).
  const bool stale_for_lanes = model_.rules.sense.previous_step_notices;
  if (stale_for_lanes) {  // dense_of_ordinal_ is current: sense() filled it for the 2019 rules
    const std::span<const std::uint32_t> previous = state.previous_notice_vehicle();
    for (std::size_t slot = 0; slot < previous.size(); ++slot) {
      const std::uint32_t o = previous[slot];
      stale_vehicle_[slot] = o != kNone && state.status()[o] == VehicleStatus::running ? dense_of_ordinal_[o] : kNone;
      stale_distance_[slot] = state.previous_notice_distance()[slot];
    }
  }
  const CrossNotices stale{stale_vehicle_, stale_distance_};
  for (std::uint32_t i = 0; i < n; ++i) {
    // CityFlow looks at conflict points near a junction, unless the vehicle is stopping at its stop line.
    if (near_junction_[i] == 0 || holds_at_line_[i] != 0) continue;
    const std::uint32_t d = state.drivable()[i];
    const bool on_link = model_.is_link(d);
    const std::uint32_t link = on_link ? d : next_drivable_[i];
    const double to_link_start = on_link ? state.position_m(i) : -(model_.drivables[d].length_m - state.position_m(i));
    double distance = 0.0;
    std::uint32_t foe = kNone;
    const bool decided_between_steps = stale_for_lanes && !on_link && state.steps_run()[i] > 0;
    if (find_yield_point(model_, state, decided_between_steps ? stale : notices, i, link, to_link_start, dt, &distance,
                         &foe)) {
      yield_distance_[i] = distance;
      new_blocker_[i] = foe;
    }
  }
  if (stale_for_lanes) {
    const std::span<std::uint32_t> previous = state.previous_notice_vehicle();
    for (std::size_t slot = 0; slot < previous.size(); ++slot) {
      const bool noticed = cross_vehicle_[slot] != kNone;
      previous[slot] = noticed ? state.ordinal()[cross_vehicle_[slot]] : kNone;
      state.previous_notice_distance()[slot] = noticed ? cross_distance_[slot] : 0.0;  // nothing of the scratch
    }
  }
}

void Simulator::notify_crosses(const State& state) {
  for (const std::uint32_t slot : crosses_touched_) cross_vehicle_[slot] = kNone;
  crosses_touched_.clear();
  const auto notify = [&](std::uint32_t cross, std::uint32_t link, std::uint32_t vehicle, double distance) {
    const std::uint32_t side = model_.crosses[cross].link[0] == link ? 0u : 1u;
    if (cross_vehicle_[2 * cross + side] == kNone) crosses_touched_.push_back(2 * cross + side);
    cross_vehicle_[2 * cross + side] = vehicle;
    cross_distance_[2 * cross + side] = distance;
  };
  const auto distance_on = [&](std::uint32_t cross, std::uint32_t link) {
    const Cross& c = model_.crosses[cross];
    return c.distance_m[c.link[0] == link ? 0 : 1];
  };
  constexpr double kLeaveDistance = 0.0;  // CityFlow's Cross::leaveDistance
  const std::uint32_t* phase = state.phase().data();
  // Only links something is near can notify a cross: links with vehicles on them, links the last vehicle of a
  // lane came through, links the first vehicle of a lane heads into. Each link writes only its own side of its
  // own crosses, so the order links are visited in does not matter.
  links_to_notify_.clear();
  const auto consider = [&](std::uint32_t link) {
    if (link == kNone || !model_.is_link(link) || link_marked_[link] != 0) return;
    link_marked_[link] = 1;
    links_to_notify_.push_back(link);
  };
  for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
    const std::uint32_t last = state.tail()[lane];
    if (last != kNone && state.cursor()[last] > 0) {
      consider(drivable_after(model_, state.path()[last], state.cursor()[last] - 1, 0));
    }
    const std::uint32_t first = state.head()[lane];
    if (first != kNone) consider(next_drivable_[first]);
  }
  for (std::uint32_t link = model_.lane_count; link < model_.drivables.size(); ++link) {
    if (state.head()[link] != kNone) consider(link);
  }
  for (const std::uint32_t link : links_to_notify_) {
    link_marked_[link] = 0;
    const Drivable& d = model_.drivables[link];
    if (d.cross_count == 0) continue;
    // Crosses from the far end of the link backwards; each is claimed by the nearest vehicle before it.
    std::int64_t next = static_cast<std::int64_t>(d.cross_count) - 1;
    const auto cross_at = [&](std::int64_t k) { return model_.link_crosses[d.first_cross + k]; };
    // The last vehicle of the exit lane, if it came through this link, still occupies the crosses it overlaps.
    const std::uint32_t out = state.tail()[d.end_lane];
    if (out != kNone && state.cursor()[out] > 0 &&
        drivable_after(model_, state.path()[out], state.cursor()[out] - 1, 0) == link) {
      const double rear = state.position_m(out) - vehicle_length_m(model_, state, out);
      while (next >= 0) {
        const double cross_distance = d.length_m - distance_on(cross_at(next), link);
        if (cross_distance + rear < kLeaveDistance) {
          notify(cross_at(next), link, out, -(state.position_m(out) + cross_distance));
          --next;
        } else {
          break;
        }
      }
    }
    for (std::uint32_t i = state.head()[link]; i != kNone; i = state.behind()[i]) {
      const double at = state.position_m(i);
      while (next >= 0) {
        const double cross_distance = distance_on(cross_at(next), link);
        if (at > cross_distance) {
          if (at - cross_distance - vehicle_length_m(model_, state, i) <= kLeaveDistance) {
            notify(cross_at(next), link, i, cross_distance - at);
          } else {
            break;
          }
        } else {
          notify(cross_at(next), link, i, cross_distance - at);
        }
        --next;
      }
    }
    const std::uint32_t first = state.head()[d.start_lane];
    if (first != kNone && next_drivable_[first] == link && link_is_green(model_, phase, link)) {
      const double to_link = model_.drivables[d.start_lane].length_m - state.position_m(first);
      for (; next >= 0; --next) notify(cross_at(next), link, first, to_link + distance_on(cross_at(next), link));
    }
  }
}

}  // namespace kernel
