// StateDigest: canonical hashes of a State, one per field group and one over all of them, taken over the live
// parts only (running vehicles, queues, signals, counters, and per spawn only the vehicles already due, so that
// a digest does not depend on the schedule still to come). Two states that will step identically have equal
// digests; run.log records one per step, so a replay can name the first step and field that differ.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/canonical_hash.hpp"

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

// digest_state for the states after each step of one run, with the same results at a cost that follows the
// vehicles that changed rather than all spawned so far: it keeps the per-spawn sequences' hashers at every 64th
// spawn and re-hashes from below the lowest spawn the last step changed (StateCounters::lifetime_change_floor).
// A state that is not the same State object one step after the last one digested is hashed whole. Allocates only
// when constructed.
class StateDigester {
 public:
  // For a run of `spawns` spawns at most (Model::spawns.size()).
  explicit StateDigester(std::size_t spawns);

  // The digest of `state`, equal to digest_state(state). Cheap when `state` is the State object last given here,
  // stepped once since (by Simulator::step, which keeps lifetime_change_floor).
  StateDigest digest(const State& state);

 private:
  static constexpr std::size_t kChunk = 64;
  struct Checkpoint {
    CanonicalHasher lifetimes, wait_next, first_leader;
  };
  std::vector<Checkpoint> checkpoints_;  // [k]: after spawns [0, 64 k)
  std::size_t valid_chunks_ = 0;         // checkpoints [0, valid_chunks_] are of the last state digested
  std::int64_t last_tick_ = -1;
  const State* last_state_ = nullptr;  // identity only, never read through
};

}  // namespace kernel
