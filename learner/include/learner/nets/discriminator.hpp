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
  std::vector<double> labels;    // 1 expert, 0 generated
  Eigen::MatrixXd interpolates;  // the gradient penalty's points (may be empty)
};

// What D's loss is: the binary cross-entropy of GAIL (D = sigmoid(logit) = P(expert)), or the Wasserstein critic of
// WGAN-GP (the logit itself scores "expert": the loss is the generated class's mean score minus the expert's).
enum class DiscriminatorObjective { cross_entropy, wasserstein };

// What D's loss adds to its objective.
struct DiscriminatorRegularisers {
  DiscriminatorObjective objective = DiscriminatorObjective::cross_entropy;
  double entropy_bonus = 0.0;     // minus this times the mean Bernoulli entropy of sigmoid(logit) (baselines: 1e-3)
  double gradient_penalty = 0.0;  // plus this times the mean (|d logit / d input| - 1)^2 at the batch's interpolates
};

// The columns of `observations` (features x samples) with `actions` appended as a last row.
Eigen::MatrixXd state_action_inputs(const Eigen::MatrixXd& observations, const std::vector<double>& actions);

// Mean binary cross-entropy of D over `batch` (labels 1 for expert), from the logits in a numerically stable
// form, with its gradient in the discriminator's parameters added to `gradient` when not null.
double discriminator_loss(const TrainableMlp& discriminator, const DiscriminatorBatch& batch, Eigen::VectorXd* gradient,
                          MlpCache* scratch = nullptr);

// D's whole loss over `batch`: the objective (the cross-entropy above, or the critic's mean generated score minus
// its mean expert score, each class's mean over its own columns), minus the entropy bonus, plus the gradient
// penalty at batch.interpolates; its gradient added to `gradient` when not null.
double discriminator_loss(const TrainableMlp& discriminator, const DiscriminatorBatch& batch,
                          const DiscriminatorRegularisers& regularisers, Eigen::VectorXd* gradient,
                          MlpCache* scratch = nullptr);

// D (the probability of "expert") for every column of `inputs`.
std::vector<double> discriminator_probabilities(const TrainableMlp& discriminator, const Eigen::MatrixXd& inputs);

// The generator's reward -log(1 - D + 1e-8) for D's logit z (1 - D = sigmoid(-z), without the cancellation of
// 1 - sigmoid(z)).
double gail_reward_of_logit(double z);

// The generator's reward -log(1 - D + 1e-8) for every column of `inputs`.
std::vector<double> gail_rewards(const TrainableMlp& discriminator, const Eigen::MatrixXd& inputs);

// What a round of discriminator training did.
struct DiscriminatorReport {
  double loss = 0.0;                // mean BCE over both classes after training, each class weighted one half
  double expert_accuracy = 0.0;     // fraction of expert samples with D > 0.5
  double generated_accuracy = 0.0;  // fraction of generated samples with D < 0.5
  std::uint64_t steps = 0;          // Adam steps taken
};

// How much a round of discriminator training does, and with what loss.
struct DiscriminatorSchedule {
  int epochs = 10;     // passes over the generated samples (DESIGN.md), when `steps` is 0
  int steps = 0;       // else exactly this many Adam steps per round (the reference implementations: 1-16)
  int minibatch = 32;  // generated samples per step, each paired with an expert sample
  DiscriminatorRegularisers regularisers;
};

// Trains `discriminator` on minibatches of up to `schedule.minibatch` generated samples, taken in a shuffled cycle
// (a minibatch ends where its cycle does), each paired with as many expert samples taken in a shuffled cycle of
// their own: `schedule.epochs` cycles of the generated samples, or `schedule.steps` steps. With a gradient
// penalty, each pair gives one interpolate e + u (g - e), u uniform in [0, 1). Every order and u come from
// `shuffle`.
DiscriminatorReport train_discriminator(TrainableMlp& discriminator, Adam& adam, const Eigen::MatrixXd& expert,
                                        const Eigen::MatrixXd& generated, const DiscriminatorSchedule& schedule,
                                        kernel::random::RandomStream& shuffle);

// The same with DESIGN.md's schedule of `epochs` passes in minibatches of `minibatch` and the plain cross-entropy.
DiscriminatorReport train_discriminator(TrainableMlp& discriminator, Adam& adam, const Eigen::MatrixXd& expert,
                                        const Eigen::MatrixXd& generated, int epochs, int minibatch,
                                        kernel::random::RandomStream& shuffle);

// The fractions of `expert` that D calls expert (logit > 0) and of `generated` that it calls generated.
void discriminator_accuracies(const TrainableMlp& discriminator, const Eigen::MatrixXd& expert,
                              const Eigen::MatrixXd& generated, double* expert_accuracy, double* generated_accuracy);

}  // namespace learner
