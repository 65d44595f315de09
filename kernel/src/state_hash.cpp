#include "kernel/state_hash.hpp"

#include <algorithm>
#include <utility>

#include "hal/fatal.hpp"
#include "kernel/canonical_hash.hpp"

namespace kernel {

const char* state_field_name(StateField field) {
  switch (field) {
    case StateField::counters:
      return "counters";
    case StateField::vehicles:
      return "vehicles";
    case StateField::route:
      return "route_m";
    case StateField::speed:
      return "speed_mps";
    case StateField::accel:
      return "accel_mps2";
    case StateField::drivable:
      return "drivable";
    case StateField::links:
      return "lane_order";
    case StateField::conflicts:
      return "conflicts";
    case StateField::queues:
      return "queues";
    case StateField::lifetimes:
      return "lifetimes";
    case StateField::signals:
      return "signals";
    case StateField::count_:
      break;
  }
  return "?";
}

namespace {

// The hashes of the three per-spawn sequences over [0, next_spawn): lifetimes (status, entry, exit), the waiting
// queues' links and the 2019 build's first leaders (0 when the State has none).
struct SpawnHashes {
  std::uint64_t lifetimes = 0;
  std::uint64_t wait_next = 0;
  std::uint64_t first_leader = 0;
};

// Absorbs spawn `o`'s words into the three sequences' hashers.
inline void absorb_spawn(const State& state, std::size_t o, CanonicalHasher& lifetimes, CanonicalHasher& wait_next,
                         CanonicalHasher& first_leader, bool has_first_leader) {
  lifetimes.add_u32(static_cast<std::uint32_t>(state.status()[o]));
  lifetimes.add_i64(state.entry_ms()[o]);
  lifetimes.add_i64(state.exit_ms()[o]);
  wait_next.add_u32(state.wait_next()[o]);
  if (has_first_leader) first_leader.add_u32(state.first_leader()[o]);
}

StateDigest digest_with(const State& state, const SpawnHashes& spawned);

// The hashes of two sequences of the same length, absorbed in one loop so that their chains overlap.
std::pair<std::uint64_t, std::uint64_t> hash_u32_pair(std::span<const std::uint32_t> a,
                                                      std::span<const std::uint32_t> b) {
  IMIN_ASSERT(a.size() == b.size(), "hash_u32_pair of sequences of different lengths");
  CanonicalHasher ha, hb;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ha.add_u32(a[i]);
    hb.add_u32(b[i]);
  }
  return {ha.digest(), hb.digest()};
}

}  // namespace

StateDigest digest_state(const State& state) {
  CanonicalHasher lifetimes, wait_next, first_leader;
  const bool has_first_leader = !state.first_leader().empty();
  for (std::size_t o = 0; o < state.counters().next_spawn; ++o) {
    absorb_spawn(state, o, lifetimes, wait_next, first_leader, has_first_leader);
  }
  return digest_with(state, {lifetimes.digest(), wait_next.digest(), first_leader.digest()});
}

StateDigester::StateDigester(std::size_t spawns) : checkpoints_(spawns / kChunk + 1) {}

StateDigest StateDigester::digest(const State& state) {
  const StateCounters& c = state.counters();
  // Sequence elements below the floor did not change in the last step; for another State, or not one step on,
  // nothing is known.
  const bool follows = &state == last_state_ && last_tick_ >= 0 && c.tick == last_tick_ + 1;
  std::size_t chunk = follows ? std::min(valid_chunks_, c.lifetime_change_floor / kChunk) : 0;
  last_tick_ = c.tick;
  last_state_ = &state;
  IMIN_ASSERT(c.next_spawn / kChunk < checkpoints_.size(), "a StateDigester made for fewer spawns");
  const bool has_first_leader = !state.first_leader().empty();
  Checkpoint at = checkpoints_[chunk];
  for (std::size_t o = chunk * kChunk; o < c.next_spawn; ++o) {
    absorb_spawn(state, o, at.lifetimes, at.wait_next, at.first_leader, has_first_leader);
    if ((o + 1) % kChunk == 0) checkpoints_[(o + 1) / kChunk] = at;
  }
  valid_chunks_ = c.next_spawn / kChunk;
  return digest_with(state, {at.lifetimes.digest(), at.wait_next.digest(), at.first_leader.digest()});
}

namespace {

StateDigest digest_with(const State& state, const SpawnHashes& spawned) {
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
  // The per-vehicle fields' hashers are independent chains: absorbed in one loop, their multiplications overlap.
  CanonicalHasher vehicles, route, speed, accel, drivable, links, conflicts;
  for (std::uint32_t i = 0; i < n; ++i) {
    vehicles.add_u32(state.ordinal()[i]);
    route.add_f64(state.route_m()[i]);
    speed.add_f64(state.speed_mps()[i]);
    accel.add_f64(state.accel_mps2()[i]);
    drivable.add_u32(state.drivable()[i]);
    links.add_u32(state.ahead()[i]);
    conflicts.add_u32(state.blocker()[i]);
    vehicles.add_u32(state.path()[i]);
    drivable.add_f64(state.drivable_start_m()[i]);
    drivable.add_f64(state.on_drivable_m()[i]);
    links.add_u32(state.behind()[i]);
    conflicts.add_i64(state.link_entry_tick()[i]);
    vehicles.add_u32(state.cursor()[i]);
    vehicles.add_u32(state.steps_run()[i]);
    vehicles.add_f64(state.previous_route_m()[i]);
  }
  set(StateField::vehicles, vehicles.digest());
  set(StateField::route, route.digest());
  set(StateField::speed, speed.digest());
  set(StateField::accel, accel.digest());
  set(StateField::drivable, drivable.digest());
  const auto [head, tail] = hash_u32_pair(state.head(), state.tail());
  links.add_u64(head);
  links.add_u64(tail);
  set(StateField::links, links.digest());
  set(StateField::conflicts, conflicts.digest());
  {
    CanonicalHasher h;
    const auto [wait_head, wait_tail] = hash_u32_pair(state.wait_head(), state.wait_tail());
    h.add_u64(wait_head);
    h.add_u64(wait_tail);
    // Per spawn, only the vehicles already due: the rest are still as the Model made them, so a change of the
    // schedule shows at the step it first acts, not from step 1 on.
    h.add_u64(spawned.wait_next);
    if (!state.first_leader().empty()) h.add_u64(spawned.first_leader);
    if (!state.previous_notice_vehicle().empty()) {
      h.add_u64(hash_u32(state.previous_notice_vehicle(), state.previous_notice_vehicle().size()));
      h.add_u64(hash_f64(state.previous_notice_distance(), state.previous_notice_distance().size()));
    }
    set(StateField::queues, h.digest());
  }
  set(StateField::lifetimes, spawned.lifetimes);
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

}  // namespace

}  // namespace kernel
