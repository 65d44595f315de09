// Behavioural cloning (DESIGN.md section 5): the policy regresses the expert's action on its state, by Beta maximum
// likelihood (the default) or by the squared error of the Beta mean, with Adam over shuffled minibatches.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "learner/adam.hpp"
#include "learner/trainable_mlp.hpp"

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

}  // namespace learner
