// TRPO (Schulman et al., 2015) as DESIGN.md section 5 specifies it: GAE over each trajectory (an exit terminal, a
// time-limit cut bootstrapped from the value function), standardised advantages, the exact Fisher-vector product,
// conjugate gradient, a backtracking line search that accepts only a step that improves the surrogate within the
// KL bound (and otherwise leaves the policy's weights exactly as they were), then the value fit with Adam.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "learner/distributions/beta_distribution.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/optim/adam.hpp"
#include "learner/rl/rollout.hpp"

namespace learner {

// TRPO's settings (the paper's, DESIGN.md section 5).
struct TrpoOptions {
  double max_kl = 0.01;
  int cg_iterations = 10;
  double cg_damping = 0.1;
  int line_search_halvings = 10;    // the full step, then up to this many halvings
  double min_surrogate_gain = 0.0;  // a step is accepted only if the surrogate rises by more than this
  double gamma = 0.99;
  double lambda = 0.97;
  int value_epochs = 5;
  int value_minibatch = 64;
  // Policy steps per batch (issue 27): each a full TRPO step from where the last one ended (its own Fisher matrix,
  // its own KL bound), all against the sampling policy's probabilities; 1 is DESIGN.md's single step.
  int policy_steps = 1;
  // An exit is bootstrapped from the value at the trajectory's last point instead of ending the return, so that
  // leaving the network is worth what staying would be (a fix of the survival bias; DESIGN.md: terminal).
  bool bootstrap_exits = false;
};

// What one update did.
struct TrpoReport {
  bool accepted = false;           // the line search found a step
  int line_search_steps = 0;       // surrogate evaluations the line searches took (1: one full step)
  double kl = 0.0;                 // mean KL(sampling || new) after the accepted steps (0 when none)
  double surrogate_gain = 0.0;     // surrogate improvement of the accepted steps (0 when none)
  double entropy = 0.0;            // mean Beta entropy of the policy after the update, nats
  double value_loss_before = 0.0;  // mean squared error of the value function on the batch before its fit
  double value_loss = 0.0;         // and after it
  double mean_reward = 0.0;        // per sample
  int policy_steps_accepted = 0;   // of options.policy_steps
  double cg_residual = 0.0;        // |F s - g| after conjugate gradient
  // Seconds spent, when timing is asked for (bench/): gradient + FVP/CG, line search, value fit.
  double seconds_fvp_cg = 0.0;
  double seconds_line_search = 0.0;
  double seconds_value_fit = 0.0;
};

// GAE advantages (standardised) and value targets of every sample of `batch` (with rewards), from `value`.
// The value function's forward pass over the batch is left in `scratch` when given.
void advantages_of(const TrainableMlp& value, const RolloutBatch& batch, const TrpoOptions& options,
                   std::vector<double>* advantages, std::vector<double>* value_targets, MlpCache* scratch = nullptr);

// The surrogate mean over samples of exp(log pi(a|s) - old_log_prob) * advantage, with its gradient in the
// policy's parameters added to `gradient` when not null.
double trpo_surrogate(const TrainableMlp& policy, const Eigen::MatrixXd& observations,
                      const std::vector<double>& actions, const std::vector<double>& old_log_prob,
                      const std::vector<double>& advantages, Eigen::VectorXd* gradient, MlpCache* scratch = nullptr);

// The same surrogate from a forward pass of `policy` already in `cache`.
double surrogate_of_forward(const TrainableMlp& policy, const MlpCache& cache, const std::vector<double>& actions,
                            const std::vector<double>& old_log_prob, const std::vector<double>& advantages,
                            Eigen::VectorXd* gradient);

// The value loss mean over samples of (V(s) - target)^2, with its gradient added to `gradient` when not null.
// Both take an optional `scratch` cache for the forward pass, which a caller evaluating many times keeps.
double value_loss(const TrainableMlp& value, const Eigen::MatrixXd& observations, const std::vector<double>& targets,
                  Eigen::VectorXd* gradient, MlpCache* scratch = nullptr);

// The memory of an update's passes over the batch, kept between updates by a training loop so that a batch of a
// similar size needs no fresh pages (first touches of new memory cost more than the arithmetic here).
struct TrpoWorkspace {
  MlpCache policy;     // the old policy's forward pass (and the FVP's tangents)
  MlpCache trial;      // the line search's
  MlpCache value;      // the value function over the whole batch
  MlpCache minibatch;  // the value fit's
};

// One TRPO iteration on `batch`: the policy step, then the value fit (Adam, `value_adam`, minibatches shuffled by
// `shuffle`). With `time_it`, the report carries the seconds of each part. `workspace`, when given, is reused.
TrpoReport trpo_update(TrainableMlp& policy, TrainableMlp& value, Adam& value_adam, const RolloutBatch& batch,
                       const TrpoOptions& options, kernel::random::RandomStream& shuffle, bool time_it = false,
                       TrpoWorkspace* workspace = nullptr);

}  // namespace learner
