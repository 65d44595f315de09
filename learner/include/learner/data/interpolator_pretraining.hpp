// The two-step variants' interpolator (DESIGN.md section 5): InDNet's interpolator trained alone (lambda = 1) on a
// simulation of the scenario by a model-based driver (the default Krauss model), downsampled by the same cameras
// that observed the expert; and running a trained interpolator through nn/ as a float32 or int16 model.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "kernel/model.hpp"
#include "learner/nets/indnet.hpp"
#include "learner/rl/rollout.hpp"
#include "nn/model_file.hpp"

namespace learner {

// The dense points of one run of `model` (any driver but the policy, with its cameras), as a batch for the
// downsampler: features, actions x = next speed / `speed_scale_mps` clamped to (0, 1), times and sightings.
RolloutBatch simulated_batch(const kernel::Model& model, double speed_scale_mps);

// A pretrained interpolator and how well it learnt its examples (all of them: no expert data is involved).
struct PretrainedInterpolator {
  InDNet net;
  InterpolationError before;
  InterpolationError after;
  std::size_t examples = 0;
  std::uint64_t steps = 0;
};

// Trains InDNet's interpolator for `options.epochs` epochs on the downsampled run of `model` (lambda forced to 1,
// so the discriminator module plays no part), from the networks of seed `seed`.
PretrainedInterpolator pretrain_interpolator(const kernel::Model& model, InDNetOptions options, std::uint64_t seed,
                                             double speed_scale_mps);

// The outputs (kDrivingPointSize x n) of the interpolator `network` (an .imn model, float32 or int16) for the
// interpolator inputs (one column each); an int16 model sees and gives Q3.12 numbers.
Eigen::MatrixXd run_interpolator(const nn::Model& network, const Eigen::MatrixXd& inputs);

}  // namespace learner
