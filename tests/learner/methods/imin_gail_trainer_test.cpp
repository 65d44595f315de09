// ImIn-GAIL end to end on the ring, from the IDM expert's camera sightings (four cameras): on a small budget the
// interpolator's error on each iteration's fresh (held-out) generated examples falls, and the policy's RMSE_pos
// improves on the untrained policy's; the run is a function of its seed, and a resumed run equals the
// uninterrupted one; a fixed count of InDNet steps is taken, and the symmetric generated class is the sighted
// generated points then the interpolator's fill of the rollouts' gaps.
#include "learner/methods/imin_gail_trainer.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "kernel/observation_features.hpp"
#include "kernel/sim/sim_fixtures.hpp"
#include "learner/eval/evaluation.hpp"
#include "learner/ring_expert.hpp"

namespace {

constexpr int kSeconds = 120;

const imin_test::RingExpert& ring_expert() {
  static const imin_test::RingExpert expert = imin_test::simulate_ring_expert(kSeconds);
  return expert;
}

const kernel::Model& ring_model(int seconds) {
  static const kernel::Model full =
      imin_test::model_of("ring", kernel::DriverKind::policy, kSeconds, imin_test::ring_cameras());
  static const kernel::Model short_one =
      imin_test::model_of("ring", kernel::DriverKind::policy, 30, imin_test::ring_cameras());
  return seconds == kSeconds ? full : short_one;
}

learner::ImInGailOptions options(std::uint64_t seed) {
  learner::ImInGailOptions o;
  o.trainer.seed = seed;
  o.trainer.rollouts_per_iteration = 2;
  o.trainer.threads = 2;
  return o;
}

double rmse_pos_km(const learner::ImInGailTrainer& trainer) {
  const learner::FloatMlp policy = trainer.generator().float_policy();
  return learner::evaluate_policy(ring_model(kSeconds), learner::float_model(policy, 20.0f),
                                  learner::expert_tracks(ring_expert().dense), 230.0)
      .rmse_pos_km;
}

TEST(ImInGailTrainer, OnTheSparseRingExpertTheInterpolatorLearnsAndThePositionErrorFalls) {
  ASSERT_LT(ring_expert().sparse.points.size(), ring_expert().dense.points.size() / 5);
  learner::ImInGailOptions one_rollout = options(1);
  one_rollout.trainer.rollouts_per_iteration = 1;  // the smallest budget that shows it (ASan runs this test too)
  learner::ImInGailTrainer trainer(ring_model(kSeconds), one_rollout, ring_expert().sparse);
  EXPECT_GT(trainer.expert_gaps().queries.size(), 0u);
  EXPECT_EQ(trainer.expert_gaps().vehicles, 22u);
  const double before = rmse_pos_km(trainer);
  std::vector<double> held_out;
  for (int k = 0; k < 20; ++k) {
    const learner::ImInGailReport r = trainer.step();
    ASSERT_GT(r.examples, 0u);
    held_out.push_back(r.indnet.before.rmse);
    if (k % 5 == 4) {
      std::printf(
          "iteration %d: held-out interpolation rmse %.4f (speed %.3f m/s), loss %.4f (int %.4f, D %.4f), "
          "D acc %.2f/%.2f\n",
          k + 1, r.indnet.before.rmse, r.indnet.before.speed_rmse_mps, r.indnet.loss.total, r.indnet.loss.interpolation,
          r.indnet.loss.discrimination, r.indnet.expert_accuracy, r.indnet.generated_accuracy);
    }
  }
  const double after = rmse_pos_km(trainer);
  std::printf("rmse_pos %.4f km untrained, %.4f km after 20 iterations; held-out interpolation rmse %.4f -> %.4f\n",
              before, after, held_out.front(), held_out.back());
  EXPECT_LT(held_out.back(), 0.5 * held_out.front());
  EXPECT_LT(after, before);
}

TEST(ImInGailTrainer, AResumedRunEqualsTheUninterruptedOneAndTheSeedDecides) {
  learner::ImInGailTrainer uninterrupted(ring_model(30), options(3), ring_expert().sparse);
  for (int k = 0; k < 3; ++k) uninterrupted.step();
  learner::ImInGailTrainer first(ring_model(30), options(3), ring_expert().sparse);
  first.step();
  const std::vector<std::uint8_t> bytes = learner::encode_checkpoint(first.checkpoint());
  const kernel::Expected<learner::Checkpoint> c = learner::decode_checkpoint(bytes.data(), bytes.size());
  ASSERT_TRUE(c.ok()) << c.error().message;
  learner::ImInGailOptions one_thread = options(3);
  one_thread.trainer.threads = 1;
  learner::ImInGailTrainer resumed(ring_model(30), one_thread, ring_expert().sparse);
  ASSERT_TRUE(resumed.restore(c.value()).ok());
  resumed.step();
  resumed.step();
  EXPECT_EQ(resumed.weight_hash(), uninterrupted.weight_hash());
  learner::ImInGailTrainer other(ring_model(30), options(4), ring_expert().sparse);
  for (int k = 0; k < 3; ++k) other.step();
  EXPECT_NE(other.weight_hash(), uninterrupted.weight_hash());
  // A checkpoint without both InDNet modules (GAIL's, say) is refused, naming the missing part.
  learner::Checkpoint bare;
  for (const learner::CheckpointPart& p : c.value().parts) {
    if (p.name != "indnet.discriminator") bare.parts.push_back(p);
  }
  EXPECT_EQ(resumed.restore(bare).error().message, "the checkpoint has no network 'indnet.discriminator'");
  // With the gap as an interpolator input the network is another shape.
  learner::ImInGailOptions with_gap = options(3);
  with_gap.indnet.gap_input = true;
  learner::ImInGailTrainer gap(ring_model(30), with_gap, ring_expert().sparse);
  EXPECT_EQ(gap.restore(c.value()).error().message, "the checkpoint's interpolator takes 25 inputs; this run's are 26");
}

TEST(ImInGailTrainer, AnExpertWithoutGapsTrainsOnItsObservedPoints) {
  // Every vehicle seen once (its first sighting only): no gaps, but training goes on.
  learner::ExpertTrajectories once;
  for (const learner::ExpertPoint& p : ring_expert().sparse.points) {
    if (once.points.empty() || once.points.back().ordinal != p.ordinal) once.points.push_back(p);
  }
  learner::ImInGailTrainer trainer(ring_model(30), options(5), once);
  EXPECT_EQ(trainer.expert_gaps().queries.size(), 0u);
  EXPECT_EQ(trainer.expert_gaps().vehicles_without_gaps, 22u);
  const learner::ImInGailReport r = trainer.step();
  EXPECT_GT(r.indnet.steps, 0u);
  EXPECT_TRUE(std::isfinite(r.indnet.loss.total));
}

TEST(ImInGailTrainer, StepsAreCountedAndTheSymmetricGeneratedClassIsSightingsThenFills) {
  learner::ImInGailOptions o = options(8);
  o.trainer.rollouts_per_iteration = 1;
  o.indnet.steps = 6;
  learner::ImInGailTrainer trainer(ring_model(30), o, ring_expert().sparse);
  EXPECT_EQ(trainer.step().indnet.steps, 6u);
  // The class itself, on a rollout of the short ring.
  const learner::InDNet net(o.indnet, 8);
  learner::RolloutWorker worker(ring_model(30));
  const learner::FloatMlp policy = trainer.generator().float_policy();
  const learner::RolloutBatch batch = worker.run({learner::float_model(policy, 20.0f), true, 3}, 0);
  const Eigen::MatrixXd points = learner::generated_driving_points(batch);
  const learner::InterpolationSet examples = learner::downsample(batch, points, false);
  ASSERT_GT(examples.size(), 0u);
  const Eigen::MatrixXd generated = learner::symmetric_generated_class(net, points, batch, examples);
  std::size_t sighted = 0;
  for (const std::uint8_t s : batch.sighted) sighted += s;
  ASSERT_GT(sighted, 0u);
  ASSERT_EQ(static_cast<std::size_t>(generated.cols()), sighted + examples.size());
  Eigen::Index at = 0;
  for (std::size_t k = 0; k < batch.sighted.size(); ++k) {
    if (batch.sighted[k] != 0) {
      ASSERT_EQ(generated.col(at++), points.col(static_cast<Eigen::Index>(k)));
    }
  }
  EXPECT_EQ(generated.rightCols(static_cast<Eigen::Index>(examples.size())), net.interpolate(examples.inputs));
}

TEST(ImInGailTrainer, TheDiscriminatorModuleTakesItsOwnLearningRate) {
  learner::ImInGailOptions o = options(9);
  o.trainer.rollouts_per_iteration = 1;
  o.indnet.epochs = 1;
  o.indnet.discriminator_learning_rate = 0.0;  // D stays where it started; the interpolator still learns
  learner::ImInGailTrainer frozen(ring_model(30), o, ring_expert().sparse);
  const learner::InDNet start(o.indnet, 9);
  frozen.step();
  EXPECT_EQ(frozen.indnet().discriminator().parameters(), start.discriminator().parameters());
  EXPECT_NE(frozen.indnet().interpolator().parameters(), start.interpolator().parameters());
  o.indnet.discriminator_learning_rate = -1.0;  // the shared rate
  learner::ImInGailTrainer shared(ring_model(30), o, ring_expert().sparse);
  shared.step();
  EXPECT_NE(shared.indnet().discriminator().parameters(), start.discriminator().parameters());
}

// The paper's released schedule (issue 28) for InDNet: it learns in the first iteration only, then both its modules
// stay as they were while the policy keeps learning.
TEST(ImInGailTrainer, AnInDNetOfOneRoundLearnsInTheFirstIterationOnlyAndIsFrozenAfter) {
  learner::ImInGailOptions o = options(10);
  o.trainer.rollouts_per_iteration = 1;
  o.trainer.trpo.gamma = 0.0;
  o.indnet.steps = 20;
  o.indnet_rounds = 1;
  learner::ImInGailTrainer trainer(ring_model(30), o, ring_expert().sparse);
  const learner::InDNet start(o.indnet, 10);
  EXPECT_EQ(trainer.step().indnet.steps, 20u);
  const Eigen::VectorXd d = trainer.indnet().discriminator().parameters();
  const Eigen::VectorXd i = trainer.indnet().interpolator().parameters();
  EXPECT_NE(d, start.discriminator().parameters());
  const std::uint64_t policy = trainer.generator().weight_hash();
  for (int k = 0; k < 2; ++k) EXPECT_EQ(trainer.step().indnet.steps, 0u) << "round " << k + 2;
  EXPECT_EQ(trainer.indnet().discriminator().parameters(), d);
  EXPECT_EQ(trainer.indnet().interpolator().parameters(), i);
  EXPECT_NE(trainer.generator().weight_hash(), policy) << "the policy still learns";
  o.indnet_rounds = 0;  // every round otherwise
  learner::ImInGailTrainer moving(ring_model(30), o, ring_expert().sparse);
  moving.step();
  const Eigen::VectorXd first = moving.indnet().discriminator().parameters();
  EXPECT_EQ(moving.step().indnet.steps, 20u);
  EXPECT_NE(moving.indnet().discriminator().parameters(), first);
}

}  // namespace
