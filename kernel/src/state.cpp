#include "kernel/state.hpp"

#include <algorithm>
#include <cstring>

namespace kernel {
namespace {

// Lays fields out one after the other, each aligned to 8 bytes.
class LayoutCursor {
 public:
  template <class T>
  auto take(std::size_t count) {
    struct {
      std::size_t offset, count;
    } slot{bytes_, count};
    bytes_ += (count * sizeof(T) + 7u) & ~std::size_t{7};
    return slot;
  }
  std::size_t bytes() const { return bytes_; }

 private:
  std::size_t bytes_ = (sizeof(StateCounters) + 7u) & ~std::size_t{7};
};

}  // namespace

State::State(const Model& model) : capacity_(model.max_running) {
  LayoutCursor layout;
  const std::size_t n = capacity_;
  const std::size_t drivables = model.drivables.size();
  const std::size_t spawns = model.spawns.size();
  const auto assign = [](Slot& slot, auto taken) { slot = {taken.offset, taken.count}; };
  assign(layout_.ordinal, layout.take<std::uint32_t>(n));
  assign(layout_.path, layout.take<std::uint32_t>(n));
  assign(layout_.cursor, layout.take<std::uint32_t>(n));
  assign(layout_.drivable, layout.take<std::uint32_t>(n));
  assign(layout_.drivable_start, layout.take<double>(n));
  assign(layout_.on_drivable, layout.take<double>(n));
  assign(layout_.dynamics, layout.take<double>(3 * n));
  layout_.route = {layout_.dynamics.offset, n};
  layout_.speed = {layout_.dynamics.offset + n * sizeof(double), n};
  layout_.accel = {layout_.dynamics.offset + 2 * n * sizeof(double), n};
  assign(layout_.ahead, layout.take<std::uint32_t>(n));
  assign(layout_.behind, layout.take<std::uint32_t>(n));
  assign(layout_.blocker, layout.take<std::uint32_t>(n));
  assign(layout_.link_entry, layout.take<std::int64_t>(n));
  assign(layout_.steps_run, layout.take<std::uint32_t>(n));
  assign(layout_.previous_route, layout.take<double>(n));
  assign(layout_.head, layout.take<std::uint32_t>(drivables));
  assign(layout_.tail, layout.take<std::uint32_t>(drivables));
  assign(layout_.wait_head, layout.take<std::uint32_t>(model.lane_count));
  assign(layout_.wait_tail, layout.take<std::uint32_t>(model.lane_count));
  assign(layout_.wait_next, layout.take<std::uint32_t>(spawns));
  assign(layout_.status, layout.take<VehicleStatus>(spawns));
  assign(layout_.entry, layout.take<std::int64_t>(spawns));
  assign(layout_.exit, layout.take<std::int64_t>(spawns));
  // The 2019 build's first leaders only exist in its models, so other models pay nothing for them.
  const bool leaders = model.rules.sense.paper_leaders, notices = model.rules.sense.previous_step_notices;
  assign(layout_.first_leader, layout.take<std::uint32_t>(leaders ? spawns : 0));
  assign(layout_.previous_notice_vehicle, layout.take<std::uint32_t>(notices ? 2 * model.crosses.size() : 0));
  assign(layout_.previous_notice_distance, layout.take<double>(notices ? 2 * model.crosses.size() : 0));
  assign(layout_.phase, layout.take<std::uint32_t>(model.signals.size()));
  assign(layout_.phase_left, layout.take<std::int64_t>(model.signals.size()));
  arena_.assign(layout.bytes() / sizeof(std::uint64_t), 0);

  counters() = StateCounters{};
  std::ranges::fill(head(), kNone);
  std::ranges::fill(tail(), kNone);
  std::ranges::fill(wait_head(), kNone);
  std::ranges::fill(wait_tail(), kNone);
  std::ranges::fill(wait_next(), kNone);
  std::ranges::fill(status(), VehicleStatus::scheduled);
  std::ranges::fill(entry_ms(), -1);
  std::ranges::fill(exit_ms(), -1);
  std::ranges::fill(first_leader(), kNone);
  std::ranges::fill(previous_notice_vehicle(), kNone);
  for (std::size_t s = 0; s < model.signals.size(); ++s) {
    phase()[s] = 0;
    phase_left_ms()[s] = model.phases[model.signals[s].first_phase].duration_ms;
  }
}

State::State(const State& other) = default;

State& State::operator=(const State& other) {
  if (this == &other) return *this;
  if (arena_.size() == other.arena_.size()) {
    std::memcpy(arena_.data(), other.arena_.data(), arena_.size() * sizeof(std::uint64_t));
  } else {
    arena_ = other.arena_;
  }
  capacity_ = other.capacity_;
  layout_ = other.layout_;
  return *this;
}

}  // namespace kernel
