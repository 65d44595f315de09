// InDNet, ImIn-GAIL's interpolator-discriminator network (the paper's section "Interpolation-Discriminator";
// DESIGN.md section 5). The interpolator maps two consecutive sightings of a vehicle and the time since the first to
// the driving point in between: h_s = ReLU(W_s p_s + b_s) and h_e = ReLU(W_e p_e + b_e) (10 units each, separate
// weights), then an MLP of three layers on [h_s, h_e, t_i - t_s] (ReLU, ReLU, tanh) gives the normalised point. The
// discriminator module, two layers (ReLU, then a sigmoid), scores a driving point: D = P(expert). Both train on one
// loss, lambda L_INT + (1 - lambda) L_D, where L_INT is the mean squared interpolation error on the downsampled
// generated examples and L_D the binary cross-entropy with the generated dense points as one class and the
// interpolated expert points (and the observed sparse ones) as the other, so that the discrimination gradient
// reaches the interpolator through the points it interpolates.
//
// The interpolator is one sequential network, so that nn/ runs and exports it like the policy: its first layer
// holds both embeddings as diagonal blocks and passes the time inputs through (weight 1, and ReLU keeps them, as
// they are positive). Those structural entries are fixed: a mask zeroes their gradient, so Adam never moves them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "learner/data/interpolation_set.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/optim/adam.hpp"

namespace learner {

// InDNet's shape and training settings (the paper's Table "Hyper-parameter settings": batch 32, 10 epochs, learning
// rate 1e-4, lambda 0.5).
struct InDNetOptions {
  std::uint32_t embedding = 10;  // units of h_s and of h_e
  std::vector<std::uint32_t> interpolator_hidden = {32, 32};
  std::vector<std::uint32_t> discriminator_hidden = {32};
  bool gap_input = false;  // (t_e - t_s) as a further interpolator input
  double lambda = 0.5;
  bool observed_expert = true;  // the observed sparse points join the expert class
  // The share of every expert minibatch drawn from the observed points (the rest interpolated), or below 0 to pool
  // both and draw from the pool (the paper: each in proportion to its count).
  double observed_share = -1.0;
  bool discrimination_into_interpolator = true;  // false: L_D's gradient stops at the interpolated points
  int epochs = 10;
  int steps = 0;  // > 0: exactly this many Adam steps per round instead of the epochs (issue 27's D schedule)
  int minibatch = 32;
  AdamOptions adam{1e-4};
  // The discriminator module's own Adam learning rate, below 0 to take adam's (issue 27: a weaker D beside a
  // well-trained interpolator).
  double discriminator_learning_rate = -1.0;
  // The discriminator module's Adam settings.
  AdamOptions discriminator_adam() const {
    AdamOptions a = adam;
    if (discriminator_learning_rate >= 0.0) a.learning_rate = discriminator_learning_rate;
    return a;
  }
};

// The two modules.
class InDNet {
 public:
  InDNet() = default;
  // Networks of `options`' shape, weights N(0, 1 / fan_in) (an embedding's fan-in is its own point's size) from
  // RandomStream(seed, .) streams of their own; biases 0.
  InDNet(const InDNetOptions& options, std::uint64_t seed);

  const TrainableMlp& interpolator() const { return interpolator_; }
  TrainableMlp& interpolator() { return interpolator_; }
  const TrainableMlp& discriminator() const { return discriminator_; }
  TrainableMlp& discriminator() { return discriminator_; }
  // 1 for every trained parameter of the interpolator, 0 for the fixed structure of its first layer.
  const Eigen::VectorXd& interpolator_mask() const { return mask_; }

  // The interpolated normalised points (kDrivingPointSize x n) for interpolator inputs (one column each).
  Eigen::MatrixXd interpolate(const Eigen::MatrixXd& inputs) const;

 private:
  TrainableMlp interpolator_;
  TrainableMlp discriminator_;
  Eigen::VectorXd mask_;
};

// Whether `mlp` has the interpolator's structure (block-diagonal embeddings and pass-through time inputs), as a
// reason when it does not ("" when it does): a file that claims to be an interpolator is checked before use.
std::string interpolator_structure_error(const TrainableMlp& mlp);

// One minibatch of the joint loss.
struct InDNetBatch {
  Eigen::MatrixXd examples;       // interpolator inputs of generated examples
  Eigen::MatrixXd answers;        // their known points
  Eigen::MatrixXd generated;      // generated dense points (the class "generated")
  Eigen::MatrixXd expert_gaps;    // interpolator inputs of expert gaps (class "expert", through the interpolator)
  Eigen::MatrixXd expert_points;  // observed expert points (class "expert", directly)
};

// The joint loss and its parts.
struct InDNetLoss {
  double total = 0.0;
  double interpolation = 0.0;   // mean over examples and entries of the squared error
  double discrimination = 0.0;  // half the mean BCE of each class (a class without samples adds 0)
};

// The loss of `net` on `batch`; adds its gradients in the interpolator's parameters (masked) and the
// discriminator's to the vectors given (either may be null).
InDNetLoss indnet_loss(const InDNet& net, const InDNetBatch& batch, const InDNetOptions& options,
                       Eigen::VectorXd* interpolator_gradient, Eigen::VectorXd* discriminator_gradient);

// Root mean squared error (normalised units, over every entry) of the interpolator on `set` (with answers), and
// that of the speed entry alone in m/s.
struct InterpolationError {
  double rmse = 0.0;
  double speed_rmse_mps = 0.0;
  std::size_t examples = 0;
};
InterpolationError interpolation_error(const InDNet& net, const InterpolationSet& set);

// What one round of InDNet training did.
struct InDNetReport {
  InDNetLoss loss;                     // over the last cycle's minibatches, averaged
  double expert_accuracy = 0.0;        // after training: the expert class (gaps and observed points) with D > 0.5
  double generated_accuracy = 0.0;     // generated points with D < 0.5
  double interpolated_accuracy = 0.0;  // the interpolated expert points alone with D > 0.5
  double observed_accuracy = 0.0;      // the observed expert points alone with D > 0.5 (whether or not they train)
  InterpolationError before;           // on this round's generated examples before training on them (held out)
  InterpolationError after;
  std::uint64_t steps = 0;
};

// Trains `net` for `options.epochs` passes over the generated points in minibatches of `options.minibatch` (or for
// `options.steps` steps, a minibatch ending where its pass does), each step pairing them with as many generated
// examples and expert samples, each taken in a shuffled cycle of its own;
// every order comes from `shuffle`. `expert_points` is used only with options.observed_expert.
InDNetReport train_indnet(InDNet& net, Adam& interpolator_adam, Adam& discriminator_adam,
                          const Eigen::MatrixXd& generated, const InterpolationSet& examples,
                          const Eigen::MatrixXd& expert_gaps, const Eigen::MatrixXd& expert_points,
                          const InDNetOptions& options, kernel::random::RandomStream& shuffle);

}  // namespace learner
