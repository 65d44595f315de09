// StateDigest: canonical hashes of a State, one per field group and one over all of them, taken over the live
// parts only (running vehicles, queues, signals, counters, and per spawn only the vehicles already due, so that
// a digest does not depend on the schedule still to come). Two states that will step identically have equal
// digests; run.log records one per step, so a replay can name the first step and field that differ.
#pragma once

#include <array>
#include <cstdint>

#include "kernel/state.hpp"

namespace kernel {

// The field groups of a digest, in the order they are hashed and written.
enum class StateField : std::uint8_t {
  counters, vehicles, route, speed, accel, drivable, links, conflicts, queues, lifetimes, signals, count_
};

inline constexpr std::size_t kStateFieldCount = static_cast<std::size_t>(StateField::count_);

// The name of a field group as run.log and `imin replay` print it.
const char* state_field_name(StateField field);

// Hashes of one State.
struct StateDigest {
  std::array<std::uint64_t, kStateFieldCount> fields{};
  std::uint64_t total = 0;  // hash of the field hashes, in order
};

// The digest of `state`.
StateDigest digest_state(const State& state);

}  // namespace kernel
