// State: everything that changes while a Model runs, as one value. All of it lives in a single arena sized by the
// Model at construction; stepping only reads and writes that arena, so copying a State is a snapshot, assigning
// one back is a restore, and two copies step identically. Running vehicles are stored densely, in entry order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/model.hpp"

namespace kernel {

// The fields of a State, written once: X(accessor, element type, layout slot) for each (State::State gives each
// slot its place in the arena). An X-macro, as MuJoCo's mjxmacro.h lists mjData's arrays, so that the mutable and
// read-only accessors and the layout cannot disagree.
#define IMIN_STATE_FIELDS(X)                                                                                 \
  /* Running vehicles, dense index i in [0, counters().running): */                                          \
  X(ordinal, std::uint32_t, ordinal) /* spawn ordinal */                                                     \
  X(path, std::uint32_t, path)       /* Model::paths index */                                                \
  X(cursor, std::uint32_t, cursor)   /* position in the path */                                              \
  X(drivable, std::uint32_t, drivable)                                                                       \
  X(drivable_start_m, double, drivable_start) /* route distance where the drivable begins */                 \
  X(on_drivable_m, double, on_drivable)       /* distance from the drivable's start (CityFlow's dis) */      \
  X(dynamics, double, dynamics)               /* the integrator's vector: route, speed, accel */             \
  X(route_m, double, route)                   /* route distance of the front bumper (in dynamics) */         \
  X(speed_mps, double, speed)                 /* (in dynamics) */                                            \
  X(accel_mps2, double, accel)                /* (in dynamics) */                                            \
  X(ahead, std::uint32_t, ahead)              /* vehicle in front, same drivable */                          \
  X(behind, std::uint32_t, behind)                                                                           \
  X(blocker, std::uint32_t, blocker) /* the foe it yields to */                                              \
  X(link_entry_tick, std::int64_t, link_entry)                                                               \
  X(steps_run, std::uint32_t, steps_run)      /* steps since entry */                                        \
  X(previous_route_m, double, previous_route) /* at the last point */                                        \
  /* Per drivable: the front-most and the last vehicle on it (dense indices, kNone when empty). */           \
  X(head, std::uint32_t, head)                                                                               \
  X(tail, std::uint32_t, tail)                                                                               \
  /* Per lane: the queue of vehicles waiting to enter it (spawn ordinals, linked by wait_next). */           \
  X(wait_head, std::uint32_t, wait_head)                                                                     \
  X(wait_tail, std::uint32_t, wait_tail)                                                                     \
  /* Per spawn ordinal: */                                                                                   \
  X(wait_next, std::uint32_t, wait_next)                                                                     \
  X(status, VehicleStatus, status)                                                                           \
  X(entry_ms, std::int64_t, entry) /* -1 until it enters */                                                  \
  X(exit_ms, std::int64_t, exit)   /* -1 until it leaves */                                                  \
  /* The lane's last vehicle (spawn ordinal) when the spawn was created: the 2019 build's first leader, kept \
     for its first step; empty unless the Model's rules keep paper leaders (cityflow_rules.hpp). */          \
  X(first_leader, std::uint32_t, first_leader)                                                               \
  /* Per conflict point and side, the vehicle (spawn ordinal, kNone for none) and distance the previous      \
     step's notices gave; empty unless the rules decide with them. */                                        \
  X(previous_notice_vehicle, std::uint32_t, previous_notice_vehicle)                                         \
  X(previous_notice_distance, double, previous_notice_distance)                                              \
  /* Per signal: the current phase (index within the signal) and the time left in it. */                     \
  X(phase, std::uint32_t, phase)                                                                             \
  X(phase_left_ms, std::int64_t, phase_left)

// Where a vehicle of the spawn schedule is in its life.
enum class VehicleStatus : std::uint8_t { scheduled, waiting, running, finished };

// Aggregate counters of a run.
struct StateCounters {
  std::int64_t tick = 0;         // steps taken
  std::uint32_t next_spawn = 0;  // ordinal of the first spawn not yet due
  std::uint32_t running = 0;     // dense vehicles [0, running)
  std::uint32_t waiting = 0;
  std::uint32_t entered = 0;  // vehicles that ever started to run
  std::uint32_t finished = 0;
  std::uint64_t vehicle_steps = 0;  // sum over steps of the running count after the step
  std::uint64_t collision_interventions = 0;
  std::int64_t finished_travel_ms = 0;  // sum of (exit - entry) over finished vehicles
  // A driver's next speed that was NaN or infinite (a diverged policy network): set to 0 m/s so that the state
  // stays finite, and counted, with the first one's step and vehicle, for the caller to refuse the run
  // (Simulator::check_finite_speeds). Not part of the state hash (always 0 in a usable run).
  std::uint64_t non_finite_speeds = 0;
  std::int64_t first_non_finite_tick = -1;
  std::uint32_t first_non_finite_ordinal = 0;
  // The lowest spawn ordinal whose lifetime (status, entry, exit) or waiting-queue link (wait_next) Simulator::step
  // changed in the step just taken, or the step's first new ordinal when none: what StateDigester must hash again.
  // 0 in a State not stepped yet. Not part of the state hash.
  std::uint32_t lifetime_change_floor = 0;
};

// The mutable simulation state of one Model.
class State {
 public:
  // A State at time 0 for `model`: nothing spawned yet, signals at phase 0 of their cycles.
  explicit State(const Model& model);
  State(const State& other);
  State& operator=(const State& other);  // same Model only; never allocates then
  ~State() = default;

  // Simulated time after the steps taken so far, milliseconds.
  std::int64_t time_ms(const Model& model) const { return counters().tick * model.interval_ms; }

  StateCounters& counters() { return *reinterpret_cast<StateCounters*>(arena_.data()); }
  const StateCounters& counters() const { return *reinterpret_cast<const StateCounters*>(arena_.data()); }

  // Every field, mutable and read-only, from the one list of IMIN_STATE_FIELDS (below the class).
#define IMIN_STATE_ACCESSORS(name, type, slot)                 \
  std::span<type> name() { return field<type>(layout_.slot); } \
  std::span<const type> name() const { return field<type>(layout_.slot); }
  IMIN_STATE_FIELDS(IMIN_STATE_ACCESSORS)
#undef IMIN_STATE_ACCESSORS

  // Position of running vehicle i on its current drivable, metres from its start. It is kept as CityFlow keeps it
  // (the step's displacement added, each drivable's length subtracted on leaving it), not as route distance minus
  // the drivable's start, whose round-off grows with the route and is not CityFlow's (docs/KERNEL.md).
  double position_m(std::uint32_t i) const { return on_drivable_m()[i]; }

  // Vehicles the arena has room for on the network at once.
  std::uint32_t capacity() const { return capacity_; }
  // Bytes of the arena: the whole memory of this State.
  std::size_t arena_bytes() const { return arena_.size() * sizeof(std::uint64_t); }

 private:
  struct Slot {
    std::size_t offset = 0;  // in bytes from the arena start
    std::size_t count = 0;
  };
  template <class T>
  std::span<T> field(Slot slot) {
    return {reinterpret_cast<T*>(reinterpret_cast<std::byte*>(arena_.data()) + slot.offset), slot.count};
  }
  template <class T>
  std::span<const T> field(Slot slot) const {
    return {reinterpret_cast<const T*>(reinterpret_cast<const std::byte*>(arena_.data()) + slot.offset), slot.count};
  }

  std::vector<std::uint64_t> arena_;
  std::uint32_t capacity_ = 0;
  struct Layout {
#define IMIN_STATE_SLOT(name, type, slot) Slot slot;
    IMIN_STATE_FIELDS(IMIN_STATE_SLOT)
#undef IMIN_STATE_SLOT
  };
  Layout layout_;
};

}  // namespace kernel
