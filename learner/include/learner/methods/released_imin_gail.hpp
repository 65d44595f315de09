// The paper's released ImIn-GAIL (wingsweihua/imingail @ 7d2d187, imitation/gail/main.py with --interpolated
// interpolated): GAIL whose discriminator is the released reconstruction discriminator
// (nets/reconstruction_discriminator.hpp) over [x_s, x_e, dt] rows: the expert's released rows of its sparse points
// against the generator's [x, x, 0], the generator rewarded -log(1 - D + 1e-8) at D(R([x, x, 0])). The
// discriminator learns in the first `rounds` iterations only (the released code: once, 500 whole-batch steps after
// episode 0), then is frozen. It never fills a gap: the released "interpolator" reconstructs the generator's rows.
// A learner::Method, the `imin-gail` row with --released-variant.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "learner/methods/gail_trainer.hpp"
#include "learner/nets/reconstruction_discriminator.hpp"

namespace learner {

// The released variant's settings beyond TRPO's.
struct ReleasedImInGailOptions {
  TrainerOptions trainer;
  int steps = 500;       // Adam steps per round of the discriminator
  int minibatch = 2048;  // generated rows per step, each paired with an expert row
  int rounds = 1;        // the discriminator learns in the first this-many iterations (0: every one)
  AdamOptions adam;      // learning rate 1e-3, as released
  std::uint32_t hidden = 32;
};

// The loop.
class ReleasedImInGail : public TrpoImitation {
 public:
  // A trainer for `model` (policy driver; must outlive it) imitating `expert_rows` (released_interpolation_rows).
  ReleasedImInGail(const kernel::Model& model, ReleasedImInGailOptions options, Eigen::MatrixXd expert_rows);
  ReleasedImInGail(const ReleasedImInGail&) = delete;
  ReleasedImInGail& operator=(const ReleasedImInGail&) = delete;

  const ReconstructionDiscriminator& network() const { return net_; }

  // Method: the checkpoint is TRPO's parts and "reconstruction", "discriminator" (each with its .adam) and
  // "discriminator.shuffle".
  IterationReport iterate() override;
  Checkpoint checkpoint() const override;
  kernel::Expected<void> restore(const Checkpoint& checkpoint) override;
  TrainedResult result() const override;
  std::uint64_t weight_hash() const override;

 private:
  void reward(RolloutBatch& batch);

  ReleasedImInGailOptions options_;
  Eigen::MatrixXd expert_;
  ReconstructionDiscriminator net_;
  Adam reconstruction_adam_, discriminator_adam_;
  kernel::random::RandomStream shuffle_;
  DiscriminatorReport last_;
};

}  // namespace learner
