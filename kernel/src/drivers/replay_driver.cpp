// The `replay` driver: each vehicle drives the speed a recorded run drove at the same point of its life (its
// k-th running step); past the end of the record it keeps its speed.
#include "drivers/drivers.hpp"

namespace kernel {
namespace {

class ReplayDriver final : public Driver {
 public:
  void decide(const DecideContext& context, std::span<double> next_speed) const override {
    const Model& model = context.model;
    const State& state = context.state;
    for (std::uint32_t i = 0; i < next_speed.size(); ++i) {
      const std::uint32_t ordinal = state.ordinal()[i];
      const std::uint32_t first = model.replay_first[ordinal];
      const std::uint32_t index = first + state.steps_run()[i];
      next_speed[i] = index < model.replay_first[ordinal + 1] ? model.replay_speeds[index] : state.speed_mps()[i];
    }
  }
};

}  // namespace

// A namespace-scope instance: built before main, so the first step registers no destructor (which allocates).
const ReplayDriver kReplayDriver;

const Driver& replay_driver() { return kReplayDriver; }

}  // namespace kernel
