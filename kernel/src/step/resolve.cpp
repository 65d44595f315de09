// Stages 5 and 6, resolve and observe: the collision guard, moves across drivables along each path, exits with
// travel times, the signal clock, and the step's points handed to the sink.
#include <algorithm>
#include <limits>

#include "kernel/simulator.hpp"
#include "step/lane_lists.hpp"
#include "step/path_walk.hpp"

namespace kernel {

void Simulator::resolve(State& state, ObservationSink* sink) {
  StateCounters& counters = state.counters();
  const std::uint32_t n = counters.running;
  const std::int64_t now = counters.tick * model_.interval_ms;
  std::span<double> route = state.route_m();
  std::span<double> on_drivable = state.on_drivable_m();
  std::span<double> speed = state.speed_mps();

  // Collision guard: nobody ends the step closer than zero to the leader it sensed (within a nanometre of
  // round-off). Displacements only shrink, so passes until nothing changes terminate; on a ring, where leaders
  // form a cycle, a pass per vehicle bounds them.
  constexpr double kTolerance = 1e-9;
  std::uint32_t passes = 0;
  // The guard keeps to the vehicle really ahead; the 2019 rules may have driven by another (sense.cpp).
  const bool v2019 = model_.rules.sense.paper_leaders;
  const std::vector<std::uint32_t>& guard_leader = v2019 ? guard_leader_ : leader_;
  const std::vector<double>& guard_gap = v2019 ? guard_gap_ : gap_;
  for (bool changed = true; changed && passes <= n; ++passes) {
    changed = false;
    for (const std::uint32_t i : sense_order_) {
      const std::uint32_t l = guard_leader[i];
      if (l == kNone || l == i) continue;
      const double leader_moved = route[l] - start_route_[l];
      const double allowed = std::max(0.0, guard_gap[i] + leader_moved);  // never backwards
      if (route[i] - start_route_[i] > allowed + kTolerance) {
        on_drivable[i] = start_on_drivable_[i] + allowed;
        route[i] = state.drivable_start_m()[i] + on_drivable[i];
        speed[i] = std::min(speed[i], speed[l]);
        ++counters.collision_interventions;
        changed = true;
      }
    }
  }
  if (sink != nullptr) {
    for (std::uint32_t i = 0; i < n; ++i) points_[i].next_speed_mps = speed[i];
  }

  // Moves along the path (CityFlow: past the end of a drivable means on the next one, the position on it what is
  // left after subtracting the length of each drivable passed), and exits.
  moved_.clear();
  bool any_removed = false;
  for (std::uint32_t i = 0; i < n; ++i) {
    removed_[i] = 0;
    const std::uint32_t path = state.path()[i];
    const std::uint32_t count = model_.paths[path].count;
    std::uint32_t d = state.drivable()[i];
    std::uint32_t cursor = state.cursor()[i];
    double start = state.drivable_start_m()[i];
    double position = on_drivable[i];
    bool finished = false;
    while (position > model_.drivables[d].length_m) {
      const std::uint32_t next = drivable_after(model_, path, cursor, 1);
      if (next == kNone) {
        finished = true;
        break;
      }
      position -= model_.drivables[d].length_m;
      start += model_.drivables[d].length_m;
      cursor = (cursor + 1) % count;
      d = next;
    }
    if (finished) {
      removed_[i] = 1;
      any_removed = true;
      unlink_from(state, state.drivable()[i], i);
      const std::uint32_t ordinal = state.ordinal()[i];
      state.status()[ordinal] = VehicleStatus::finished;
      state.exit_ms()[ordinal] = now;
      counters.lifetime_change_floor = std::min(counters.lifetime_change_floor, ordinal);
      ++counters.finished;
      counters.finished_travel_ms += now - state.entry_ms()[ordinal];
      if (sink != nullptr) sink->on_exit(ordinal, state.entry_ms()[ordinal], now);
      points_[i].end = TrajectoryEnd::exit;
      continue;
    }
    if (position != on_drivable[i]) {  // on a new drivable (or, on a ring, the same one again)
      unlink_from(state, state.drivable()[i], i);
      state.drivable()[i] = d;
      state.cursor()[i] = cursor;
      state.drivable_start_m()[i] = start;
      on_drivable[i] = position;
      route[i] = start + position;
      state.link_entry_tick()[i] = model_.is_link(d) ? counters.tick : std::numeric_limits<std::int64_t>::max();
      moved_.emplace_back(position, i);
    }
  }
  // Newcomers join the back of their drivable, farthest first (CityFlow sorts them the same way); ties by
  // spawn ordinal keep the order total.
  std::sort(moved_.begin(), moved_.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    return state.ordinal()[a.second] < state.ordinal()[b.second];
  });
  for (const auto& [position, i] : moved_) append_to(state, state.drivable()[i], i);
  order_guard(state);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t b = new_blocker_[i];
    state.blocker()[i] = (b != kNone && removed_[b] == 0) ? b : kNone;
    state.previous_route_m()[i] = start_route_[i];
    ++state.steps_run()[i];
  }
  if (any_removed) {
    // Stable compaction of the dense arrays, then every cross-reference renumbered.
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < n; ++i) remap_[i] = removed_[i] ? kNone : kept++;
    const auto compact = [&](auto span) {
      for (std::uint32_t i = 0; i < n; ++i) {
        if (remap_[i] != kNone) span[remap_[i]] = span[i];
      }
    };
    compact(state.ordinal());
    compact(state.path());
    compact(state.cursor());
    compact(state.drivable());
    compact(state.drivable_start_m());
    compact(state.on_drivable_m());
    compact(state.route_m());
    compact(state.speed_mps());
    compact(state.accel_mps2());
    compact(state.ahead());
    compact(state.behind());
    compact(state.blocker());
    compact(state.link_entry_tick());
    compact(state.steps_run());
    compact(state.previous_route_m());
    const auto renumber = [&](std::uint32_t& index) {
      if (index != kNone) index = remap_[index];
    };
    for (std::uint32_t i = 0; i < kept; ++i) {
      renumber(state.ahead()[i]);
      renumber(state.behind()[i]);
      renumber(state.blocker()[i]);
    }
    for (std::uint32_t d = 0; d < model_.drivables.size(); ++d) {
      renumber(state.head()[d]);
      renumber(state.tail()[d]);
    }
    counters.running = kept;
  }
  advance_signals(state);
  ++counters.tick;
  counters.vehicle_steps += counters.running;
  points_count_ = sink != nullptr ? n : 0;
  // The step that reaches the model's duration cuts every trajectory still running (later steps, if the caller
  // takes any, mark nothing).
  const std::int64_t end_ms = counters.tick * model_.interval_ms;
  if (sink != nullptr && end_ms >= model_.duration_ms && end_ms - model_.interval_ms < model_.duration_ms) {
    for (std::uint32_t i = 0; i < n; ++i) {
      if (points_[i].end == TrajectoryEnd::none) points_[i].end = TrajectoryEnd::time_limit;
    }
  }
}

void Simulator::order_guard(State& state) {
  // The second half of the collision guard: vehicles that were not leader and follower when the step began
  // (two lane links merging into one lane) may meet on the drivable they both moved onto. Each follower that
  // overlaps the vehicle ahead is put right behind it, on the previous drivable of its path if need be.
  constexpr double kTolerance = 1e-9;
  std::span<double> route = state.route_m();
  std::span<double> speed = state.speed_mps();
  // Only drivables that received vehicles this step can hold a new pair; a follower put back onto its previous
  // drivable adds that one to the list.
  guard_drivables_.clear();
  const auto look_at = [&](std::uint32_t d) {
    if (guard_marked_[d] != 0) return;
    guard_marked_[d] = 1;
    guard_drivables_.push_back(d);
  };
  for (const auto& [position, i] : moved_) look_at(state.drivable()[i]);
  for (std::uint32_t pass = 0; pass <= state.counters().running; ++pass) {
    bool changed = false;
    for (std::size_t g = 0; g < guard_drivables_.size(); ++g) {
      const std::uint32_t d = guard_drivables_[g];
      for (std::uint32_t i = state.head()[d]; i != kNone; i = state.behind()[i]) {
        const std::uint32_t a = state.ahead()[i];
        if (a == kNone) continue;
        const double rear = state.position_m(a) - vehicle_length_m(model_, state, a);
        if (state.position_m(i) <= rear + kTolerance) continue;
        ++state.counters().collision_interventions;
        changed = true;
        speed[i] = std::min(speed[i], speed[a]);
        if (rear >= 0.0 || state.cursor()[i] == 0) {
          state.on_drivable_m()[i] = std::max(rear, 0.0);
          route[i] = state.drivable_start_m()[i] + state.on_drivable_m()[i];
          continue;
        }
        // Back onto the previous drivable, at the distance behind the leader's rear, as its front-most vehicle.
        const std::uint32_t previous = drivable_after(model_, state.path()[i], state.cursor()[i] - 1, 0);
        unlink_from(state, d, i);
        --state.cursor()[i];
        state.drivable()[i] = previous;
        state.drivable_start_m()[i] -= model_.drivables[previous].length_m;
        state.on_drivable_m()[i] = model_.drivables[previous].length_m + rear;
        route[i] = state.drivable_start_m()[i] + state.on_drivable_m()[i];
        insert_by_position(state, previous, i);
        look_at(previous);
        break;  // this drivable's list changed under the walk; the next pass looks again
      }
    }
    if (!changed) break;
  }
  for (const std::uint32_t d : guard_drivables_) guard_marked_[d] = 0;
}

void Simulator::observe(const State&, ObservationSink* sink) {
  if (sink == nullptr) return;
  for (std::uint32_t i = 0; i < points_count_; ++i) sink->on_point(points_[i]);
}

}  // namespace kernel
