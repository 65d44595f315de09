// The remedies of issue 27 that GAIL and ImIn-GAIL share, each off by default (DESIGN.md's settings), and the
// pieces that apply them: which generated points D learns from, where the generator is rewarded and how, and
// whether the policy starts from behavioural cloning. docs/LEARNER.md ("Learning that beats calibration") has the
// ablation of each.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/rl/rollout.hpp"

namespace learner {

// The generator's reward from D's logit z (D = sigmoid(z) = P(expert)).
enum class RewardForm {
  gail,   // -log(1 - D + 1e-8): always positive, so a longer trajectory earns more (the survival bias)
  logit,  // log D - log(1 - D) = z (AIRL's form): negative where D calls a point generated
};

// The shared remedies.
struct AdversarialOptions {
  // D's generated class holds only the points the expert's cameras would have seen (RolloutBatch::sighted), so
  // that where a point lies cannot tell the classes apart.
  bool observation_matched = false;
  // The generator is rewarded at those points only (0 elsewhere), so that the reward matches D's training set.
  bool sighted_rewards = false;
  RewardForm reward = RewardForm::gail;
  // Epochs of behavioural cloning on the expert's points (minibatch 64, Adam at `warm_start_lr`) before the first
  // iteration.
  int warm_start_epochs = 0;
  double warm_start_lr = 1e-3;
};

// The columns of `inputs` (one per sample of `batch`) that D learns from as generated: every one, or with
// `observation_matched` the sighted ones.
Eigen::MatrixXd generated_class(const Eigen::MatrixXd& inputs, const RolloutBatch& batch,
                                const AdversarialOptions& options);

// The rewards of `batch`'s samples from D's logits `z` (one per sample): by options.reward, and 0 at unsighted
// points with `sighted_rewards`.
std::vector<double> adversarial_rewards(const Eigen::MatrixXd& z, const RolloutBatch& batch,
                                        const AdversarialOptions& options);

// `policy` after `epochs` epochs of behavioural cloning (Beta likelihood) on `expert`'s points with a fresh Adam
// of rate `learning_rate` and the shuffle stream (seed, streams::kWarmStartShuffle); unchanged for 0 epochs.
TrainableMlp warm_started_policy(const TrainableMlp& policy, const ExpertTrajectories& expert, double speed_scale_mps,
                                 int epochs, std::uint64_t seed, double learning_rate = 1e-3);

}  // namespace learner
