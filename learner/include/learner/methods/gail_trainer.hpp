// GAIL (Ho and Ermon, 2016; DESIGN.md section 5) with TRPO as the generator's update: each iteration the
// discriminator D(s, a) learns to tell the expert's points from the rollouts' (10 epochs, minibatch 32, Adam, on
// balanced minibatches), then every generated point is rewarded -log(1 - D + 1e-8) and TRPO takes its step. The
// remedies of issue 27 are options, each off by default: D's schedule (steps per round, batch, a replay of recent
// rounds, a freeze above an accuracy) and loss (entropy bonus, gradient penalty, a Wasserstein critic whose
// rewards are scaled by their running deviation), observation matching, the reward's form and a behavioural-cloning
// warm start (adversarial_options.hpp). The checkpoint holds the discriminator (and the replay and reward scale
// when they are used) beside the policy and value function, so a resumed run equals an uninterrupted one bit for
// bit. A learner::Method (row "gail" of the method-kind table).
#pragma once

#include <Eigen/Core>
#include <memory>

#include <deque>

#include "learner/methods/adversarial_options.hpp"
#include "learner/methods/method.hpp"
#include "learner/nets/discriminator.hpp"
#include "learner/rl/reward_scale.hpp"
#include "learner/rl/trpo_trainer.hpp"

namespace learner {

// GAIL's settings beyond TRPO's.
struct GailOptions {
  TrainerOptions trainer;
  DiscriminatorSchedule discriminator;  // 10 epochs of minibatch 32, the cross-entropy
  AdamOptions discriminator_adam;       // learning rate 1e-3
  std::vector<std::uint32_t> discriminator_hidden = {32, 32};
  int replay_rounds = 1;         // D's generated class: the points of the last this-many rounds (1: this round's)
  double freeze_accuracy = 2.0;  // no D training in a round that starts with both accuracies at least this (>1: off)
  int discriminator_rounds = 0;  // D learns in the first this-many iterations only, then is frozen (0: every one)
  AdversarialOptions adversarial;
};

// One GAIL iteration's report.
struct GailReport {
  TrpoIterationReport generator;  // mean_return is the mean GAIL return
  DiscriminatorReport discriminator;
};

// What GAIL and ImIn-GAIL share: a TRPO generator whose rewards a discriminator gives (injected as its reward
// function), and the Method verbs that only read it.
class TrpoImitation : public Method {
 public:
  const TrpoTrainer& generator() const { return *generator_; }
  std::uint64_t iterations_done() const override { return generator_->iteration(); }
  std::uint64_t planned_iterations() const override {
    return static_cast<std::uint64_t>(generator_->options().iterations);
  }
  const TrainableMlp* policy() const override { return &generator_->policy(); }
  // Replaces the policy before the first iteration (the warm start); an error after it.
  kernel::Expected<void> start_policy_from(const TrainableMlp& policy) { return generator_->start_policy_from(policy); }

 protected:
  std::unique_ptr<TrpoTrainer> generator_;  // made by the derived constructor, with its reward
};

// The loop.
class GailTrainer : public TrpoImitation {
 public:
  // A trainer for `model` (policy driver; must outlive it) imitating `expert_inputs` (features and action per column,
  // learner::state_action_inputs of the expert's points).
  GailTrainer(const kernel::Model& model, GailOptions options, Eigen::MatrixXd expert_inputs);
  GailTrainer(const GailTrainer&) = delete;
  GailTrainer& operator=(const GailTrainer&) = delete;

  // One iteration: rollouts, discriminator, rewards, TRPO; with every figure.
  GailReport step();

  const TrainableMlp& discriminator() const { return discriminator_; }

  // Method: iterate() is step() as named figures; the checkpoint is TRPO's parts and "discriminator",
  // "discriminator.adam", "discriminator.shuffle".
  IterationReport iterate() override;
  Checkpoint checkpoint() const override;
  kernel::Expected<void> restore(const Checkpoint& checkpoint) override;
  TrainedResult result() const override;
  std::uint64_t weight_hash() const override;

 private:
  void reward(RolloutBatch& batch);

  // The generated class of this round and the replayed ones before it.
  Eigen::MatrixXd generated_pool(const Eigen::MatrixXd& generated);

  GailOptions options_;
  Eigen::MatrixXd expert_;
  TrainableMlp discriminator_;
  Adam discriminator_adam_;
  kernel::random::RandomStream discriminator_stream_;
  std::deque<Eigen::MatrixXd> replay_;  // the generated classes of the last replay_rounds - 1 rounds, oldest first
  RunningRewardScale reward_scale_;     // the Wasserstein critic's
  DiscriminatorReport last_;
};

// The figures of a TRPO iteration whose discriminator classified `expert_accuracy` and `generated_accuracy` of
// its classes right (GAIL's and ImIn-GAIL's progress lines and train.log records).
std::vector<Figure> generator_figures(const TrpoIterationReport& report, double expert_accuracy,
                                      double generated_accuracy);

// The TRPO settings of a method's setup: its seed, budget, threads, speed scale and options "rollouts",
// "policy-steps" and "bootstrap-exits".
TrainerOptions trainer_options(const MethodSetup& setup);

// The shared remedies of a method's setup (options "observation-matched", "sighted-rewards", "logit-reward",
// "warm-start-epochs", "warm-start-lr").
AdversarialOptions adversarial_options(const MethodSetup& setup);

// Starts `method`'s policy from behavioural cloning on the setup's expert when "warm-start-epochs" asks for it.
kernel::Expected<void> warm_start(TrpoImitation& method, const MethodSetup& setup);

}  // namespace learner
