// Behavioural cloning (DESIGN.md section 5): the policy regresses the expert's action on its state, by Beta maximum
// likelihood (the default) or by the squared error of the Beta mean, with Adam over shuffled minibatches. BcTrainer
// is a learner::Method (row "bc" of the method-kind table), one epoch an iteration.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/random/random_stream.hpp"
#include "learner/methods/method.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/optim/adam.hpp"
#include "learner/training/checkpoint.hpp"

namespace learner {

// Which loss behavioural cloning minimises.
enum class BcLoss { beta_likelihood, mean_squared_error };

// BC's settings.
struct BcOptions {
  BcLoss loss = BcLoss::beta_likelihood;
  int epochs = 50;
  int minibatch = 64;
};

// The loss over a batch: minus the mean Beta log-likelihood of the actions, or the mean of (Beta mean - action)^2,
// with its gradient in the policy's parameters added to `gradient` when not null.
double bc_loss(const TrainableMlp& policy, const Eigen::MatrixXd& observations, const std::vector<double>& actions,
               BcLoss loss, Eigen::VectorXd* gradient, MlpCache* scratch = nullptr);

// Trains `policy` on (observations, actions) and returns the loss over all of them at the end.
double train_bc(TrainableMlp& policy, Adam& adam, const Eigen::MatrixXd& observations,
                const std::vector<double>& actions, const BcOptions& options, kernel::random::RandomStream& shuffle);

// BC one epoch at a time, with the state a checkpoint needs (the policy, its Adam state, the shuffle stream and
// the epoch count), so that a run resumed after epoch k equals the uninterrupted one bit for bit.
class BcTrainer : public Method {
 public:
  // A policy of tanh `hidden` layers (weights from streams::kBcPolicyInit) regressing `actions` on
  // `observations` (one column per point) for `options.epochs` epochs, one per iteration; the shuffle stream is
  // streams::kBcShuffle.
  BcTrainer(Eigen::MatrixXd observations, std::vector<double> actions, BcOptions options, std::uint64_t seed,
            std::vector<std::uint32_t> hidden = {32, 32}, AdamOptions adam = {});

  // Trains one epoch and returns the loss over all points after it.
  double epoch();

  std::uint64_t epochs_done() const { return epochs_done_; }

  // Method: an iteration is an epoch (figure "loss"); the checkpoint's parts are "policy", "policy.adam" and
  // "shuffle".
  IterationReport iterate() override;
  std::uint64_t iterations_done() const override { return epochs_done_; }
  std::uint64_t planned_iterations() const override { return planned_; }
  Checkpoint checkpoint() const override;
  kernel::Expected<void> restore(const Checkpoint& checkpoint) override;
  const TrainableMlp* policy() const override { return &policy_; }
  TrainedResult result() const override;
  std::uint64_t weight_hash() const override;

  // The action scale of the result (next speed = action x this, m/s); 20 by default.
  void set_speed_scale(double speed_scale_mps) { speed_scale_mps_ = speed_scale_mps; }

 private:
  Eigen::MatrixXd observations_;
  std::vector<double> actions_;
  BcOptions options_;
  std::uint64_t seed_;
  TrainableMlp policy_;
  Adam adam_;
  kernel::random::RandomStream shuffle_;
  std::uint64_t epochs_done_ = 0;
  std::uint64_t planned_ = 0;
  double speed_scale_mps_ = 20.0;
};

}  // namespace learner
