// GAIL's discriminator (DESIGN.md section 5): D(s, a) = sigmoid(MLP(s, a)), an MLP of 2 x 32 tanh units over the
// observation features and the action, D = P(expert). It is trained by binary cross-entropy with Adam on balanced
// minibatches (as many expert as generated samples per step), and gives the generator the reward
// r = -log(1 - D + 1e-8) per generated point.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/optim/adam.hpp"

namespace learner {

// The reward's guard against log(0).
inline constexpr double kRewardEpsilon = 1e-8;

// Labelled inputs of the discriminator: one column per sample (features, then the action).
struct DiscriminatorBatch {
  Eigen::MatrixXd inputs;
  std::vector<double> labels;  // 1 expert, 0 generated
};

// The columns of `observations` (features x samples) with `actions` appended as a last row.
Eigen::MatrixXd state_action_inputs(const Eigen::MatrixXd& observations, const std::vector<double>& actions);

// Mean binary cross-entropy of D over `batch` (labels 1 for expert), from the logits in a numerically stable
// form, with its gradient in the discriminator's parameters added to `gradient` when not null.
double discriminator_loss(const TrainableMlp& discriminator, const DiscriminatorBatch& batch, Eigen::VectorXd* gradient,
                          MlpCache* scratch = nullptr);

// D (the probability of "expert") for every column of `inputs`.
std::vector<double> discriminator_probabilities(const TrainableMlp& discriminator, const Eigen::MatrixXd& inputs);

// The generator's reward -log(1 - D + 1e-8) for every column of `inputs`.
std::vector<double> gail_rewards(const TrainableMlp& discriminator, const Eigen::MatrixXd& inputs);

// What a round of discriminator training did.
struct DiscriminatorReport {
  double loss = 0.0;                // mean BCE over both classes after training, each class weighted one half
  double expert_accuracy = 0.0;     // fraction of expert samples with D > 0.5
  double generated_accuracy = 0.0;  // fraction of generated samples with D < 0.5
  std::uint64_t steps = 0;          // Adam steps taken
};

// Trains `discriminator` for `epochs` passes over the generated samples in minibatches of `minibatch`, each step
// pairing them with as many expert samples (taken in a shuffled cycle); both orders come from `shuffle`.
DiscriminatorReport train_discriminator(TrainableMlp& discriminator, Adam& adam, const Eigen::MatrixXd& expert,
                                        const Eigen::MatrixXd& generated, int epochs, int minibatch,
                                        kernel::random::RandomStream& shuffle);

}  // namespace learner
