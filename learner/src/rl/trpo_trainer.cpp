#include "learner/rl/trpo_trainer.hpp"

#include <algorithm>

#include "hal/clock.hpp"
#include "kernel/canonical_hash.hpp"
#include "kernel/observation_features.hpp"
#include "learner/streams.hpp"

namespace learner {
namespace {

std::vector<std::uint32_t> widths(const TrainerOptions& options, std::uint32_t outputs) {
  std::vector<std::uint32_t> w = {static_cast<std::uint32_t>(kernel::kFeatureCount)};
  w.insert(w.end(), options.hidden.begin(), options.hidden.end());
  w.push_back(outputs);
  return w;
}

}  // namespace

double mean_return(const RolloutBatch& batch) {
  if (batch.trajectories.empty()) return 0.0;
  double total = 0.0;
  for (const Trajectory& t : batch.trajectories) {
    double sum = 0.0;
    for (std::size_t k = 0; k < t.count; ++k) sum += batch.rewards[t.first + k];
    total += sum;
  }
  return total / static_cast<double>(batch.trajectories.size());
}

TrpoTrainer::TrpoTrainer(const kernel::Model& model, TrainerOptions options, RewardFunction reward)
    : model_(model),
      options_(std::move(options)),
      reward_(std::move(reward)),
      policy_(initial_trainable_mlp(widths(options_, 2), nn::Activation::tanh, options_.seed, streams::kPolicyInit)),
      value_(initial_trainable_mlp(widths(options_, 1), nn::Activation::tanh, options_.seed, streams::kValueInit)),
      value_adam_(value_.parameter_count(), options_.value_adam),
      rollout_seeds_(options_.seed, streams::kRolloutSeeds),
      shuffle_(options_.seed, streams::kValueShuffle) {
  if (options_.window_ms > 0) {
    // The windows that end before the run does: the released code updates at t = 50, 100, ... < the episode's
    // length and drops the points after the last update (a run no longer than one window is one window).
    for (std::int64_t end = options_.window_ms; end < model.duration_ms || window_models_.empty();
         end += options_.window_ms) {
      kernel::Model cut = model;
      cut.duration_ms = std::min(end, model.duration_ms);
      window_models_.push_back(std::move(cut));
    }
  }
}

TrpoIterationReport TrpoTrainer::iterate() {
  TrpoIterationReport report;
  const FloatMlp behaviour = to_float_mlp(policy_);
  std::vector<std::uint64_t> seeds(static_cast<std::size_t>(std::max(options_.rollouts_per_iteration, 1)));
  for (std::uint64_t& s : seeds) s = rollout_seeds_.next_u64();
  std::uint64_t clock = hal::monotonic_ns();
  const auto lap = [&clock] {
    const std::uint64_t now = hal::monotonic_ns();
    const double seconds = static_cast<double>(now - clock) * 1e-9;
    clock = now;
    return seconds;
  };
  // The released schedule: the whole first episode without an update, then window after window.
  const bool whole = window_models_.empty() || iteration_ == 0;
  const std::size_t window = whole ? 0 : static_cast<std::size_t>((iteration_ - 1) % window_models_.size());
  const kernel::Model& model = whole ? model_ : window_models_[window];
  const std::int64_t from_ms = whole ? 0 : static_cast<std::int64_t>(window) * options_.window_ms;
  RolloutBatch batch = collect_rollouts(model, float_model(behaviour, static_cast<float>(options_.speed_scale_mps)),
                                        seeds, options_.threads, from_ms);
  report.seconds_rollout = lap();
  reward_(batch);
  report.seconds_reward = lap();
  report.samples = batch.samples();
  report.mean_return = mean_return(batch);
  if (window_models_.empty() || iteration_ > 0) {
    report.update = trpo_update(policy_, value_, value_adam_, batch, options_.trpo, shuffle_, false, &workspace_);
  }
  report.seconds_update = lap();
  report.iteration = ++iteration_;
  return report;
}

kernel::Expected<void> TrpoTrainer::start_policy_from(const TrainableMlp& policy) {
  if (iteration_ != 0) return kernel::Error{"the policy can be replaced before the first iteration only"};
  if (const std::string why = layer_mismatch(policy, policy_, "policy"); !why.empty()) {
    return kernel::Error{"the starting policy does not fit: " + why};
  }
  policy_ = policy;
  return {};
}

Checkpoint TrpoTrainer::checkpoint() const {
  Checkpoint c;
  c.method = "trpo";
  c.seed = options_.seed;
  c.iteration = iteration_;
  c.put_network("policy", policy_);
  c.put_trained("value", value_, value_adam_);
  c.put_stream("rollout_seeds", rollout_seeds_);
  c.put_stream("value.shuffle", shuffle_);
  return c;
}

kernel::Expected<void> TrpoTrainer::restore(const Checkpoint& c) {
  const PartRestore parts = PartRestore(c)
                                .network("policy", policy_)
                                .trained("value", value_, value_adam_)
                                .stream("rollout_seeds", rollout_seeds_)
                                .stream("value.shuffle", shuffle_);
  if (kernel::Expected<void> fits = parts.check(); !fits.ok()) return fits;
  const CheckpointPart& seeds = *c.find("rollout_seeds");
  const CheckpointPart& shuffle = *c.find("value.shuffle");
  if (seeds.stream.seed() != options_.seed || shuffle.stream.seed() != options_.seed) {
    return kernel::Error{"the checkpoint was made with seed " + std::to_string(seeds.stream.seed()) + "; expected " +
                         std::to_string(options_.seed)};
  }
  parts.assign();
  iteration_ = c.iteration;
  return {};
}

std::uint64_t TrpoTrainer::weight_hash() const {
  kernel::CanonicalHasher hasher;
  for (const Eigen::VectorXd* v :
       {&policy_.parameters(), &value_.parameters(), &value_adam_.first_moment(), &value_adam_.second_moment()}) {
    hasher.add_u64(static_cast<std::uint64_t>(v->size()));
    for (Eigen::Index k = 0; k < v->size(); ++k) hasher.add_f64((*v)[k]);
  }
  hasher.add_u64(value_adam_.steps());
  return hasher.digest();
}

}  // namespace learner
