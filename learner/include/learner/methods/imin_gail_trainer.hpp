// ImIn-GAIL (the paper's Algorithm 1; DESIGN.md section 5): each iteration rolls the policy out, rewards every
// generated point -log(1 - D + 1e-8) with InDNet's discriminator module, takes the TRPO step, then interpolates the
// sparse expert with InDNet's interpolator, downsamples the rollouts by the model's cameras into interpolation
// examples with known answers, and trains InDNet on the joint loss. The checkpoint holds the interpolator and the
// discriminator beside the policy and value function, so a resumed run equals an uninterrupted one bit for bit.
// A learner::Method (row "imin-gail" of the method-kind table).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "learner/data/gap_filling.hpp"
#include "learner/methods/adversarial_options.hpp"
#include "learner/methods/gail_trainer.hpp"
#include "learner/methods/method.hpp"
#include "learner/nets/indnet.hpp"
#include "learner/rl/trpo_trainer.hpp"

namespace learner {

// ImIn-GAIL's settings beyond TRPO's.
struct ImInGailOptions {
  TrainerOptions trainer;
  InDNetOptions indnet;
  AdversarialOptions adversarial;  // the shared remedies (observation matching: D's generated class is sighted)
  // D's generated class made as the expert class is: the sighted generated points as they are, and the points
  // between sightings re-interpolated by the current interpolator from the rollouts' own sightings (so that
  // interpolation artefacts are no cue); DESIGN.md: every generated point as driven.
  bool symmetric_generated = false;
  int indnet_rounds = 0;  // InDNet learns in the first this-many iterations only, then is frozen (0: every one)
};

// D's generated class with `symmetric_generated`: the sighted columns of `points` (one per sample of `batch`), then
// `net`'s interpolation of every example of `examples` (the rollouts' gaps).
Eigen::MatrixXd symmetric_generated_class(const InDNet& net, const Eigen::MatrixXd& points, const RolloutBatch& batch,
                                          const InterpolationSet& examples);

// One iteration's report.
struct ImInGailReport {
  TrpoIterationReport generator;  // mean_return is the mean reward-sum of the rollouts
  InDNetReport indnet;
  std::size_t examples = 0;     // generated interpolation examples of the iteration
  double seconds_indnet = 0.0;  // wall seconds of the InDNet update (reporting only)
};

// The loop.
class ImInGailTrainer : public TrpoImitation {
 public:
  // A trainer for `model` (policy driver, with the cameras the expert was observed by; must outlive it) imitating
  // the sparse expert `sparse` (points in vehicle, then time order).
  ImInGailTrainer(const kernel::Model& model, ImInGailOptions options, const ExpertTrajectories& sparse);
  ImInGailTrainer(const ImInGailTrainer&) = delete;
  ImInGailTrainer& operator=(const ImInGailTrainer&) = delete;

  // Replaces the interpolator's initial weights by `pretrained` (an interpolator of this run's shape, e.g. one
  // pretrained for the two-step variants) before the first iteration; refuses another shape or structure.
  kernel::Expected<void> start_from_interpolator(const TrainableMlp& pretrained);

  // One iteration of Algorithm 1, with every figure.
  ImInGailReport step();

  const InDNet& indnet() const { return net_; }
  // What the expert's sparse data gave: gaps to interpolate and vehicles without any.
  const ExpertGaps& expert_gaps() const { return gaps_; }

  // Method: iterate() is step() as named figures; the checkpoint is TRPO's parts and "interpolator",
  // "interpolator.adam", "indnet.discriminator", "indnet.discriminator.adam", "indnet.shuffle"; the result is the
  // policy and the interpolator.
  IterationReport iterate() override;
  Checkpoint checkpoint() const override;
  kernel::Expected<void> restore(const Checkpoint& checkpoint) override;
  TrainedResult result() const override;
  std::uint64_t weight_hash() const override;
  std::vector<std::pair<std::string, std::string>> facts() const override;
  std::vector<std::string> warnings() const override;

 private:
  ImInGailOptions options_;
  ExpertGaps gaps_;
  Eigen::MatrixXd expert_points_;
  InDNet net_;
  Adam interpolator_adam_;
  Adam discriminator_adam_;
  kernel::random::RandomStream shuffle_;
  RolloutBatch last_batch_;      // the rollouts the TRPO step just used, for the InDNet update
  Eigen::MatrixXd last_points_;  // their normalised driving points (rewarded, downsampled and discriminated)
};

}  // namespace learner
