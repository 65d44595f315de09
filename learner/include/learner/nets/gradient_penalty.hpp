// The gradient penalty of WGAN-GP (Gulrajani et al., 2017) and DAC (Kostrikov et al., 2019): for a network f of one
// output, the mean over sample points x of (|df/dx| - 1)^2, which keeps a discriminator's slope near 1 between the
// expert's and the generator's points so that its rewards do not saturate. Its gradient in f's parameters is the
// derivative of the input gradient itself: reverse mode through the backward pass ("double backprop"), exact for
// every activation of TrainableMlp.
#pragma once

#include <Eigen/Core>

#include "learner/nets/trainable_mlp.hpp"

namespace learner {

// The mean over the columns x of `points` (inputs x samples) of (|d f / d x| - 1)^2 for the one-output network
// `net`, with `weight` times its gradient in the parameters added to `gradient` when not null. A column whose input
// gradient is exactly zero contributes 1 and no gradient (the norm has no derivative there).
double input_gradient_penalty(const TrainableMlp& net, const Eigen::MatrixXd& points, double weight,
                              Eigen::VectorXd* gradient, MlpCache* scratch = nullptr);

// The input gradient d f / d x (inputs x samples) of the one-output network `net` at the columns of `points`.
Eigen::MatrixXd input_gradient(const TrainableMlp& net, const Eigen::MatrixXd& points);

}  // namespace learner
