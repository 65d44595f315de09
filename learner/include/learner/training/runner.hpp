// The training runner: the one loop every method of the method-kind table trains in. It decides whether to continue
// from the checkpoint beside the output, restores the method (refusing a checkpoint of another method, seed or
// shape), then iterates until the method is finished: after each iteration it checks that the policy is finite,
// writes train.log and the checkpoint atomically (in that order, so a log never lacks an iteration its checkpoint
// holds), shows a progress line and stops between iterations when asked to. An interrupted or failed run keeps
// everything it reported as written; rerunning the same command continues it bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "kernel/expected.hpp"
#include "learner/methods/method_kind.hpp"
#include "learner/training/train_log.hpp"

namespace learner {

// When to continue from an existing checkpoint.
enum class Resume {
  automatic,  // when the checkpoint is there and the log beside it records the same training (rerun = continue)
  always,     // --resume: the checkpoint must be there
  never,      // --fresh: start over
};

// How the runner talks to its caller: progress lines (rewritten in place on a terminal; `last` ends the line),
// notes (one line each: why it continues or starts over), and whether to stop between iterations.
struct RunnerHooks {
  std::function<void(const std::string& line, bool last)> show = [](const std::string&, bool) {};
  std::function<void(const std::string& note)> note = [](const std::string&) {};
  std::function<bool()> stop_requested = [] { return false; };
  // Figures measured outside the method after an iteration (a learning curve's evaluation of the method as it
  // stands), appended to that iteration's record and progress line; they must not change the method.
  std::function<std::vector<Figure>(const Method& method, std::uint64_t iteration)> measure =
      [](const Method&, std::uint64_t) { return std::vector<Figure>{}; };
};

// What a training run ended with.
struct TrainingOutcome {
  bool stopped = false;    // stopped on request between iterations; the checkpoint holds `done`
  std::uint64_t done = 0;  // iterations done (all runs of the same command together)
  bool resumed = false;    // continued from the checkpoint
};

// Trains `method` (built from `kind`'s row with the training seed `seed`) with the run's identity `header` (its
// identity, budget and threads; facts, unit, records and result are the runner's), checkpointing to
// `checkpoint_path` (tagged with the kind's name and the seed) and logging to `log_path`.
// Errors name the file: a checkpoint that cannot be read or resumed, a training that diverged ("training diverged
// at iteration 3: the policy's weights are no longer finite; m.ckpt keeps iteration 2"), a file that cannot be
// written.
kernel::Expected<TrainingOutcome> run_training(Method& method, const MethodKind& kind, std::uint64_t seed,
                                               const TrainLog& header, const std::string& checkpoint_path,
                                               const std::string& log_path, Resume resume, const RunnerHooks& hooks);

// Figures as a line's text: "  name value  name value" with each figure's decimals.
std::string figures_text(const std::vector<Figure>& figures);

// The progress line of an iteration: "<unit> k/N  name value ...  <elapsed> s, ETA <left> s".
std::string progress_line(const std::string& unit, const IterationReport& report, std::uint64_t planned,
                          double elapsed_s, std::uint64_t done_here, std::uint64_t left);

}  // namespace learner
