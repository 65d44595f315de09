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

// Where a vehicle of the spawn schedule is in its life.
enum class VehicleStatus : std::uint8_t { scheduled, waiting, running, finished };

// Aggregate counters of a run.
struct StateCounters {
  std::int64_t tick = 0;                   // steps taken
  std::uint32_t next_spawn = 0;            // ordinal of the first spawn not yet due
  std::uint32_t running = 0;               // dense vehicles [0, running)
  std::uint32_t waiting = 0;
  std::uint32_t entered = 0;               // vehicles that ever started to run
  std::uint32_t finished = 0;
  std::uint64_t vehicle_steps = 0;         // sum over steps of the running count after the step
  std::uint64_t collision_interventions = 0;
  std::int64_t finished_travel_ms = 0;     // sum of (exit - entry) over finished vehicles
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

  // Running vehicles, dense index i in [0, counters().running):
  std::span<std::uint32_t> ordinal() { return field<std::uint32_t>(layout_.ordinal); }       // spawn ordinal
  std::span<std::uint32_t> path() { return field<std::uint32_t>(layout_.path); }             // Model::paths index
  std::span<std::uint32_t> cursor() { return field<std::uint32_t>(layout_.cursor); }         // position in the path
  std::span<std::uint32_t> drivable() { return field<std::uint32_t>(layout_.drivable); }
  std::span<double> drivable_start_m() { return field<double>(layout_.drivable_start); }     // route distance where it begins
  std::span<double> route_m() { return field<double>(layout_.route); }      // route distance of the front bumper
  std::span<double> speed_mps() { return field<double>(layout_.speed); }
  std::span<double> accel_mps2() { return field<double>(layout_.accel); }
  std::span<std::uint32_t> ahead() { return field<std::uint32_t>(layout_.ahead); }    // vehicle in front, same drivable
  std::span<std::uint32_t> behind() { return field<std::uint32_t>(layout_.behind); }
  std::span<std::uint32_t> blocker() { return field<std::uint32_t>(layout_.blocker); }  // the foe it yields to
  std::span<std::int64_t> link_entry_tick() { return field<std::int64_t>(layout_.link_entry); }
  std::span<std::uint32_t> steps_run() { return field<std::uint32_t>(layout_.steps_run); }    // steps since entry
  std::span<double> previous_route_m() { return field<double>(layout_.previous_route); }  // at the last point
  // The integrator's vector: route_m, speed_mps and accel_mps2, back to back (capacity each).
  std::span<double> dynamics() { return field<double>(layout_.dynamics); }

  // Per drivable: the front-most and the last vehicle on it (dense indices, kNone when empty).
  std::span<std::uint32_t> head() { return field<std::uint32_t>(layout_.head); }
  std::span<std::uint32_t> tail() { return field<std::uint32_t>(layout_.tail); }
  // Per lane: the queue of vehicles waiting to enter it (spawn ordinals, linked by wait_next).
  std::span<std::uint32_t> wait_head() { return field<std::uint32_t>(layout_.wait_head); }
  std::span<std::uint32_t> wait_tail() { return field<std::uint32_t>(layout_.wait_tail); }
  // Per spawn ordinal:
  std::span<std::uint32_t> wait_next() { return field<std::uint32_t>(layout_.wait_next); }
  std::span<VehicleStatus> status() { return field<VehicleStatus>(layout_.status); }
  std::span<std::int64_t> entry_ms() { return field<std::int64_t>(layout_.entry); }   // -1 until it enters
  std::span<std::int64_t> exit_ms() { return field<std::int64_t>(layout_.exit); }     // -1 until it leaves
  // The lane's last vehicle (spawn ordinal) when the spawn was created: the 2019 build's first leader, kept for
  // its first step; empty unless the Model follows CityFlow 2019.
  std::span<std::uint32_t> first_leader() { return field<std::uint32_t>(layout_.first_leader); }
  // Per conflict point and side, the vehicle (spawn ordinal, kNone for none) and distance the previous step's
  // notifications gave: what a vehicle on a lane decides with in the 2019 build; empty unless it follows 2019.
  std::span<std::uint32_t> previous_notice_vehicle() { return field<std::uint32_t>(layout_.previous_notice_vehicle); }
  std::span<double> previous_notice_distance() { return field<double>(layout_.previous_notice_distance); }
  // Per signal: the current phase (index within the signal) and the time left in it.
  std::span<std::uint32_t> phase() { return field<std::uint32_t>(layout_.phase); }
  std::span<std::int64_t> phase_left_ms() { return field<std::int64_t>(layout_.phase_left); }

  // Read-only views of the same fields.
  std::span<const std::uint32_t> ordinal() const { return field<std::uint32_t>(layout_.ordinal); }
  std::span<const std::uint32_t> path() const { return field<std::uint32_t>(layout_.path); }
  std::span<const std::uint32_t> cursor() const { return field<std::uint32_t>(layout_.cursor); }
  std::span<const std::uint32_t> drivable() const { return field<std::uint32_t>(layout_.drivable); }
  std::span<const double> drivable_start_m() const { return field<double>(layout_.drivable_start); }
  std::span<const double> route_m() const { return field<double>(layout_.route); }
  std::span<const double> speed_mps() const { return field<double>(layout_.speed); }
  std::span<const double> accel_mps2() const { return field<double>(layout_.accel); }
  std::span<const std::uint32_t> ahead() const { return field<std::uint32_t>(layout_.ahead); }
  std::span<const std::uint32_t> behind() const { return field<std::uint32_t>(layout_.behind); }
  std::span<const std::uint32_t> blocker() const { return field<std::uint32_t>(layout_.blocker); }
  std::span<const std::int64_t> link_entry_tick() const { return field<std::int64_t>(layout_.link_entry); }
  std::span<const std::uint32_t> steps_run() const { return field<std::uint32_t>(layout_.steps_run); }
  std::span<const double> previous_route_m() const { return field<double>(layout_.previous_route); }
  std::span<const std::uint32_t> head() const { return field<std::uint32_t>(layout_.head); }
  std::span<const std::uint32_t> tail() const { return field<std::uint32_t>(layout_.tail); }
  std::span<const std::uint32_t> wait_head() const { return field<std::uint32_t>(layout_.wait_head); }
  std::span<const std::uint32_t> wait_tail() const { return field<std::uint32_t>(layout_.wait_tail); }
  std::span<const std::uint32_t> wait_next() const { return field<std::uint32_t>(layout_.wait_next); }
  std::span<const VehicleStatus> status() const { return field<VehicleStatus>(layout_.status); }
  std::span<const std::int64_t> entry_ms() const { return field<std::int64_t>(layout_.entry); }
  std::span<const std::int64_t> exit_ms() const { return field<std::int64_t>(layout_.exit); }
  std::span<const std::uint32_t> first_leader() const { return field<std::uint32_t>(layout_.first_leader); }
  std::span<const std::uint32_t> previous_notice_vehicle() const {
    return field<std::uint32_t>(layout_.previous_notice_vehicle);
  }
  std::span<const double> previous_notice_distance() const { return field<double>(layout_.previous_notice_distance); }
  std::span<const std::uint32_t> phase() const { return field<std::uint32_t>(layout_.phase); }
  std::span<const std::int64_t> phase_left_ms() const { return field<std::int64_t>(layout_.phase_left); }

  // Position of running vehicle i on its current drivable, metres from its start.
  double position_m(std::uint32_t i) const { return route_m()[i] - drivable_start_m()[i]; }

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
    Slot ordinal, path, cursor, drivable, drivable_start, route, speed, accel, ahead, behind, blocker, link_entry;
    Slot steps_run, previous_route, dynamics, head, tail, wait_head, wait_tail, wait_next, status, entry, exit;
    Slot first_leader, previous_notice_vehicle, previous_notice_distance, phase, phase_left;
  };
  Layout layout_;
};

}  // namespace kernel
