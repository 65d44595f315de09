#include "kernel/state_hash.hpp"

#include "kernel/canonical_hash.hpp"

namespace kernel {

const char* state_field_name(StateField field) {
  switch (field) {
    case StateField::counters: return "counters";
    case StateField::vehicles: return "vehicles";
    case StateField::route: return "route_m";
    case StateField::speed: return "speed_mps";
    case StateField::accel: return "accel_mps2";
    case StateField::drivable: return "drivable";
    case StateField::links: return "lane_order";
    case StateField::conflicts: return "conflicts";
    case StateField::queues: return "queues";
    case StateField::lifetimes: return "lifetimes";
    case StateField::signals: return "signals";
    case StateField::count_: break;
  }
  return "?";
}

StateDigest digest_state(const State& state) {
  StateDigest digest;
  const StateCounters& c = state.counters();
  const std::uint32_t n = c.running;
  const auto hash_u32 = [&](std::span<const std::uint32_t> values, std::size_t count) {
    CanonicalHasher h;
    for (std::size_t i = 0; i < count; ++i) h.add_u32(values[i]);
    return h.digest();
  };
  const auto hash_f64 = [&](std::span<const double> values, std::size_t count) {
    CanonicalHasher h;
    for (std::size_t i = 0; i < count; ++i) h.add_f64(values[i]);
    return h.digest();
  };
  const auto set = [&](StateField field, std::uint64_t value) {
    digest.fields[static_cast<std::size_t>(field)] = value;
  };
  {
    CanonicalHasher h;
    h.add_i64(c.tick);
    h.add_u32(c.next_spawn);
    h.add_u32(c.running);
    h.add_u32(c.waiting);
    h.add_u32(c.entered);
    h.add_u32(c.finished);
    h.add_u64(c.vehicle_steps);
    h.add_u64(c.collision_interventions);
    h.add_i64(c.finished_travel_ms);
    set(StateField::counters, h.digest());
  }
  {
    CanonicalHasher h;
    for (std::uint32_t i = 0; i < n; ++i) {
      h.add_u32(state.ordinal()[i]);
      h.add_u32(state.path()[i]);
      h.add_u32(state.cursor()[i]);
      h.add_u32(state.steps_run()[i]);
      h.add_f64(state.previous_route_m()[i]);
    }
    set(StateField::vehicles, h.digest());
  }
  set(StateField::route, hash_f64(state.route_m(), n));
  set(StateField::speed, hash_f64(state.speed_mps(), n));
  set(StateField::accel, hash_f64(state.accel_mps2(), n));
  {
    CanonicalHasher h;
    for (std::uint32_t i = 0; i < n; ++i) {
      h.add_u32(state.drivable()[i]);
      h.add_f64(state.drivable_start_m()[i]);
    }
    set(StateField::drivable, h.digest());
  }
  {
    CanonicalHasher h;
    for (std::uint32_t i = 0; i < n; ++i) {
      h.add_u32(state.ahead()[i]);
      h.add_u32(state.behind()[i]);
    }
    h.add_u64(hash_u32(state.head(), state.head().size()));
    h.add_u64(hash_u32(state.tail(), state.tail().size()));
    set(StateField::links, h.digest());
  }
  {
    CanonicalHasher h;
    for (std::uint32_t i = 0; i < n; ++i) {
      h.add_u32(state.blocker()[i]);
      h.add_i64(state.link_entry_tick()[i]);
    }
    set(StateField::conflicts, h.digest());
  }
  {
    CanonicalHasher h;
    h.add_u64(hash_u32(state.wait_head(), state.wait_head().size()));
    h.add_u64(hash_u32(state.wait_tail(), state.wait_tail().size()));
    // Per spawn, only the vehicles already due: the rest are still as the Model made them, so a change of the
    // schedule shows at the step it first acts, not from step 1 on.
    h.add_u64(hash_u32(state.wait_next(), c.next_spawn));
    if (!state.first_leader().empty()) h.add_u64(hash_u32(state.first_leader(), c.next_spawn));
    if (!state.previous_notice_vehicle().empty()) {
      h.add_u64(hash_u32(state.previous_notice_vehicle(), state.previous_notice_vehicle().size()));
      h.add_u64(hash_f64(state.previous_notice_distance(), state.previous_notice_distance().size()));
    }
    set(StateField::queues, h.digest());
  }
  {
    CanonicalHasher h;
    for (std::size_t o = 0; o < c.next_spawn; ++o) {
      h.add_u32(static_cast<std::uint32_t>(state.status()[o]));
      h.add_i64(state.entry_ms()[o]);
      h.add_i64(state.exit_ms()[o]);
    }
    set(StateField::lifetimes, h.digest());
  }
  {
    CanonicalHasher h;
    for (std::size_t s = 0; s < state.phase().size(); ++s) {
      h.add_u32(state.phase()[s]);
      h.add_i64(state.phase_left_ms()[s]);
    }
    set(StateField::signals, h.digest());
  }
  CanonicalHasher all;
  for (const std::uint64_t field : digest.fields) all.add_u64(field);
  digest.total = all.digest();
  return digest;
}

}  // namespace kernel
