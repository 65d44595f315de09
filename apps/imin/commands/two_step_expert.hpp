// The expert of the two-step variants (`imin train --two-step interpolator|linear`): the sparse expert with its gaps
// filled first, by a pretrained interpolator (the one given with --interpolator, or one trained here on a
// default-Krauss simulation of the scenario seen by the same cameras and written beside the output) or linearly.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "formats/run_spec.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/training/train_log.hpp"

namespace CLI {
class App;
}

namespace imin_app {

// How to fill.
struct TwoStepOptions {
  std::string fill;          // interpolator or linear
  std::string interpolator;  // a trained interpolator (.imn) to use; empty: pretrain one
  int pretraining_epochs = 50;
  double pretraining_learning_rate = 1e-3;
  std::uint64_t seed = 0;  // the pretraining's networks
  double speed_scale_mps = 20.0;
  std::string out;  // the trained model's path; a pretrained interpolator goes beside it
};

// The filled expert of `sparse` (read from `expert_path`; steps of `interval_ms`) on `spec`'s scenario (its cameras:
// the expert's, for a pretraining), with what was done appended to train.log's identity and facts.
learner::ExpertTrajectories two_step_expert(const TwoStepOptions& options, const RunSpec& spec,
                                            std::int64_t interval_ms, const learner::ExpertTrajectories& sparse,
                                            const std::string& expert_path, learner::TrainLog* log);

// Registers --two-step, --interpolator, --interpolator-epochs and --interpolator-lr on `command` (train).
void add_two_step_options(CLI::App& command, TwoStepOptions& options, std::string& interpolator);

}  // namespace imin_app
