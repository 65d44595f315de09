// TrpoTrainer: the TRPO training loop on one scenario (DESIGN.md section 5). Each iteration runs
// `rollouts_per_iteration` rollouts of the current policy (sampling, one seed each, on `threads` threads), lets a
// reward function score every sample, and takes one TRPO update. The run is a pure function of the seed: the
// networks start from (seed, stream) draws, the rollout seeds and the minibatch order come from two counter-based
// streams whose positions a checkpoint records, so a resumed run equals an uninterrupted one bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "kernel/model.hpp"
#include "learner/nets/float_mlp.hpp"
#include "learner/optim/adam.hpp"
#include "learner/rl/rollout.hpp"
#include "learner/rl/trpo.hpp"
#include "learner/training/checkpoint.hpp"

namespace learner {

// Scores every sample of a batch: fills batch.rewards (one per sample).
using RewardFunction = std::function<void(RolloutBatch& batch)>;

// The training run's settings.
struct TrainerOptions {
  std::uint64_t seed = 1;
  int iterations = 100;  // the budget (the trainer takes as many as it is asked; Method reads it)
  int rollouts_per_iteration = 1;
  int threads = 1;
  double speed_scale_mps = 20.0;                 // action x in (0, 1) times this is the next speed
  std::vector<std::uint32_t> hidden = {32, 32};  // both networks, tanh
  TrpoOptions trpo;
  AdamOptions value_adam;  // learning rate 1e-3
  // 0: each iteration rolls out the whole run and updates once. > 0: the paper's released schedule (an update every
  // window_ms of simulated time): the first iteration rolls out the whole run and makes no update (its points are
  // the reward's first, as the released discriminator pretrains on episode 0), and each later one rolls the run out
  // to the end of its window (the windows in turn) and updates on that window's points. Only windows that end before
  // the run does are used, as the released code updates at t = 50, 100, ... below the episode's length.
  std::int64_t window_ms = 0;
};

// One TRPO iteration's report.
struct TrpoIterationReport {
  std::uint64_t iteration = 0;  // 1 for the first
  std::size_t samples = 0;
  double mean_return = 0.0;  // mean over trajectories of the sum of rewards
  TrpoReport update;
  // Wall seconds of the iteration's parts (reporting only; nothing depends on them).
  double seconds_rollout = 0.0;
  double seconds_reward = 0.0;  // the reward function (GAIL: the discriminator's training)
  double seconds_update = 0.0;
};

// The loop.
class TrpoTrainer {
 public:
  // A trainer for `model` (policy driver; must outlive the trainer) scored by `reward`.
  TrpoTrainer(const kernel::Model& model, TrainerOptions options, RewardFunction reward);

  // One iteration: rollouts, rewards, TRPO update.
  TrpoIterationReport iterate();

  // Replaces the policy (same layers) before the first iteration, as a warm start; an error after it.
  kernel::Expected<void> start_policy_from(const TrainableMlp& policy);

  // Iterations taken so far.
  std::uint64_t iteration() const { return iteration_; }
  // Windows of the run (1 without window_ms): the iterations of one episode after the first.
  std::uint64_t windows() const { return window_models_.empty() ? 1 : window_models_.size(); }
  const TrainableMlp& policy() const { return policy_; }
  const TrainableMlp& value() const { return value_; }
  const TrainerOptions& options() const { return options_; }

  // The policy as a float32 network for nn/ and the kernel (its nn::Model is learner::float_model(..., scale)).
  FloatMlp float_policy() const { return to_float_mlp(policy_); }

  // The state between iterations as the parts "policy", "value", "value.adam", "rollout_seeds" and
  // "value.shuffle" (method "trpo", the seed and the iteration set), and resuming from it (same model, options and
  // reward assumed); the restore refuses a missing part, networks of another shape than the options give, and
  // streams of another seed.
  Checkpoint checkpoint() const;
  kernel::Expected<void> restore(const Checkpoint& checkpoint);

  // A hash of both networks' parameters and the Adam state (16 hex digits when printed).
  std::uint64_t weight_hash() const;

 private:
  const kernel::Model& model_;
  TrainerOptions options_;
  RewardFunction reward_;
  TrainableMlp policy_;
  TrainableMlp value_;
  Adam value_adam_;
  TrpoWorkspace workspace_;
  kernel::random::RandomStream rollout_seeds_;
  kernel::random::RandomStream shuffle_;
  std::uint64_t iteration_ = 0;
  std::vector<kernel::Model> window_models_;  // window_ms: the run cut at each window's end
};

// The mean over trajectories of the summed rewards of `batch`.
double mean_return(const RolloutBatch& batch);

}  // namespace learner
