// The discriminator of the paper's released ImIn-GAIL (wingsweihua/imingail @ 7d2d187, imitation/gail/model.py
// DiscriminatorInterpolcation, train_model.py train_discrim_interpol_pretrain): a row [x_s, x_e, dt] of two
// (features, action) points and a time step passes a reconstruction network R (rows -> 32 -> 32 -> rows, the last
// layer linear), then a discriminator D (rows -> 32 -> 32 -> 1, a logit; sigmoid = P(expert)). Its loss is the
// cross-entropy of each class's mean (generated rows [x, x, 0] against the expert's released rows) plus the mean
// squared error of R on the generated rows: R is trained to reproduce the generator's rows, and D reads R's output.
// The released networks are ReLU; these are tanh, as every network of the learner.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "kernel/random/random_stream.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/nets/discriminator.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/optim/adam.hpp"

namespace learner {

// The released rows of an expert's (sparse) points, one column each: per (vehicle, lane) group of its points in
// time order, [x, x, 0] for each point, and for each point after the group's first [x_first, x_last, t - t_prev]
// (s), x = (features, next speed / `speed_scale_mps`), as utils/log_utils.py convert_trajs_to_array_interpolate.
Eigen::MatrixXd released_interpolation_rows(const ExpertTrajectories& expert, double speed_scale_mps);

// The generator's rows [x, x, 0] of state-action columns `inputs` (features and action per column).
Eigen::MatrixXd generated_interpolation_rows(const Eigen::MatrixXd& inputs);

// The two networks.
struct ReconstructionDiscriminator {
  TrainableMlp reconstruction;
  TrainableMlp discriminator;
};

// R and D for rows of `rows` entries with `hidden` units per layer, from the seed's streams.
ReconstructionDiscriminator initial_reconstruction_discriminator(std::uint32_t rows, std::uint32_t hidden,
                                                                 std::uint64_t seed);

// D(R(x)) logits (1 x columns) of rows `x`.
Eigen::MatrixXd reconstruction_logits(const ReconstructionDiscriminator& net, const Eigen::MatrixXd& x);

// The loss over one minibatch of `generated` and `expert` rows (columns): mean softplus(z) over the generated
// (label 0) plus mean softplus(-z) over the expert (label 1) plus the mean over the generated rows' entries of
// (R(x) - x)^2; the gradients of R's and D's parameters added to `d_reconstruction` and `d_discriminator` when not
// null.
double reconstruction_discriminator_loss(const ReconstructionDiscriminator& net, const Eigen::MatrixXd& generated,
                                         const Eigen::MatrixXd& expert, Eigen::VectorXd* d_reconstruction,
                                         Eigen::VectorXd* d_discriminator);

// `steps` Adam steps on minibatches of up to `minibatch` generated rows in a shuffled cycle, each paired with as
// many expert rows from a shuffled cycle of their own (orders from `shuffle`); the report's accuracies after them.
DiscriminatorReport train_reconstruction_discriminator(ReconstructionDiscriminator& net, Adam& reconstruction_adam,
                                                       Adam& discriminator_adam, const Eigen::MatrixXd& expert,
                                                       const Eigen::MatrixXd& generated, int steps, int minibatch,
                                                       kernel::random::RandomStream& shuffle);

}  // namespace learner
