// `imin simulate` and `imin replay`: run a scenario and write its outputs; re-run a run.log and compare.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "formats/run_spec.hpp"
#include "kernel/observation.hpp"
#include "kernel/state_hash.hpp"

namespace CLI {
class App;
}

namespace imin_app {

// How a run ended.
struct RunOutcome {
  kernel::StateDigest digest;
  kernel::StateCounters counters;
};

// Steps `run` to its duration from time 0, reporting to `sink` (may be null) and calling `after_step` (may be
// empty) with the step's number (1-based) and the state after it.
RunOutcome run_steps(const PreparedRun& run, kernel::ObservationSink* sink,
                     const std::function<void(std::int64_t step, const kernel::State& state)>& after_step);

// Registers `simulate` on `app`.
void add_simulate_command(CLI::App& app);

// Registers `replay` on `app`.
void add_replay_command(CLI::App& app);

}  // namespace imin_app
