// GAIL end to end on the ring: imitating the dense IDM expert brings the policy's trajectories closer to the
// expert's (RMSE of position against the untrained policy); the run is a function of its seed, and a run resumed
// from a checkpoint equals the uninterrupted one; the discriminator's schedule options take the steps they say
// (a fixed count; observation matching trains on the sighted points only; a replay of three rounds; a freeze).
#include "learner/methods/gail_trainer.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "kernel/observation_features.hpp"
#include "kernel/sim/sim_fixtures.hpp"
#include "learner/eval/evaluation.hpp"
#include "learner/ring_expert.hpp"

namespace {

constexpr int kSeconds = 120;

// The IDM expert's dense points on the ring, as expert data, and its tracks.
struct Expert {
  learner::ExpertTrajectories data;
  Eigen::MatrixXd inputs;
};

const Expert& ring_expert() {
  static const Expert expert = [] {
    Expert e;
    e.data = imin_test::simulate_ring_expert(kSeconds).dense;
    e.inputs = learner::state_action_inputs(e.data.observations(), e.data.actions(20.0));
    return e;
  }();
  return expert;
}

const kernel::Model& ring_policy_model() {
  static const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, kSeconds);
  return model;
}

learner::GailOptions options(std::uint64_t seed) {
  learner::GailOptions o;
  o.trainer.seed = seed;
  o.trainer.rollouts_per_iteration = 2;
  o.trainer.threads = 2;
  return o;
}

double rmse_pos_km(const learner::GailTrainer& trainer) {
  const learner::FloatMlp policy = trainer.generator().float_policy();
  return learner::evaluate_policy(ring_policy_model(), learner::float_model(policy, 20.0f),
                                  learner::expert_tracks(ring_expert().data), 230.0)
      .rmse_pos_km;
}

TEST(GailTrainer, ImitatingTheDenseRingExpertHalvesThePositionError) {
  learner::GailTrainer trainer(ring_policy_model(), options(1), ring_expert().inputs);
  const double before = rmse_pos_km(trainer);
  learner::GailReport last;
  for (int k = 0; k < 30; ++k) last = trainer.step();
  std::printf("iteration 30: GAIL return %.2f, D accuracy expert %.2f generated %.2f\n", last.generator.mean_return,
              last.discriminator.expert_accuracy, last.discriminator.generated_accuracy);
  const double after = rmse_pos_km(trainer);
  std::printf("rmse_pos %.4f km untrained, %.4f km after 30 iterations\n", before, after);
  EXPECT_LT(after, 0.5 * before);
}

const kernel::Model& short_ring() {
  static const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, 30);
  return model;
}

TEST(GailTrainer, AResumedRunEqualsTheUninterruptedOneAndTheSeedDecides) {
  learner::GailTrainer uninterrupted(short_ring(), options(3), ring_expert().inputs);
  for (int k = 0; k < 3; ++k) uninterrupted.step();
  learner::GailTrainer first(short_ring(), options(3), ring_expert().inputs);
  first.step();
  const std::vector<std::uint8_t> bytes = learner::encode_checkpoint(first.checkpoint());
  const kernel::Expected<learner::Checkpoint> c = learner::decode_checkpoint(bytes.data(), bytes.size());
  ASSERT_TRUE(c.ok()) << c.error().message;
  learner::GailOptions one_thread = options(3);
  one_thread.trainer.threads = 1;
  learner::GailTrainer resumed(short_ring(), one_thread, ring_expert().inputs);
  ASSERT_TRUE(resumed.restore(c.value()).ok());
  resumed.step();
  resumed.step();
  EXPECT_EQ(resumed.weight_hash(), uninterrupted.weight_hash());
  learner::GailTrainer other(short_ring(), options(4), ring_expert().inputs);
  for (int k = 0; k < 3; ++k) other.step();
  EXPECT_NE(other.weight_hash(), uninterrupted.weight_hash());
  // A TRPO checkpoint (no discriminator) is refused, naming the missing part, and leaves the trainer as it was.
  learner::TrpoTrainer plain(short_ring(), options(3).trainer, [](learner::RolloutBatch&) {});
  const std::uint64_t before = resumed.weight_hash();
  const kernel::Expected<void> refused = resumed.restore(plain.checkpoint());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "the checkpoint has no network 'discriminator'");
  EXPECT_EQ(resumed.weight_hash(), before);
  learner::Checkpoint bare = c.value();
  bare.put_stream("discriminator", kernel::random::RandomStream(3, 0));
  EXPECT_EQ(resumed.restore(bare).error().message,
            "the checkpoint's 'discriminator' is a random stream; expected a network");
}

const kernel::Model& short_ring_with_cameras() {
  static const kernel::Model model =
      imin_test::model_of("ring", kernel::DriverKind::policy, 30, imin_test::ring_cameras());
  return model;
}

// The steps a round of D training takes over `n` generated points in one epoch of minibatch 32.
std::uint64_t one_epoch(std::size_t n) { return (n + 31) / 32; }

TEST(GailTrainer, TheDiscriminatorScheduleOptionsTakeTheStepsTheySay) {
  learner::GailOptions o = options(6);
  o.trainer.rollouts_per_iteration = 1;
  o.discriminator.epochs = 1;
  // A fixed number of steps.
  learner::GailOptions steps = o;
  steps.discriminator.steps = 5;
  learner::GailTrainer fixed(short_ring_with_cameras(), steps, ring_expert().inputs);
  EXPECT_EQ(fixed.step().discriminator.steps, 5u);
  // Observation matching: the sighted points only (the ring's four cameras see a few of the 22 x 30 points).
  learner::GailOptions matched = o;
  matched.adversarial.observation_matched = true;
  learner::GailTrainer all(short_ring_with_cameras(), o, ring_expert().inputs);
  learner::GailTrainer sighted(short_ring_with_cameras(), matched, ring_expert().inputs);
  const learner::GailReport a = all.step(), s = sighted.step();
  EXPECT_EQ(a.discriminator.steps, one_epoch(a.generator.samples));
  EXPECT_LT(s.discriminator.steps, a.discriminator.steps / 4);
  EXPECT_GE(s.discriminator.steps, 1u);
  // A replay of three rounds: the pool grows for three rounds, then stays three rounds long.
  learner::GailOptions replay = o;
  replay.replay_rounds = 3;
  learner::GailTrainer replayed(short_ring_with_cameras(), replay, ring_expert().inputs);
  std::vector<std::size_t> sizes;
  for (int k = 0; k < 4; ++k) {
    const learner::GailReport r = replayed.step();
    sizes.push_back(r.generator.samples);
    std::size_t pool = 0;
    for (std::size_t j = sizes.size() > 3 ? sizes.size() - 3 : 0; j < sizes.size(); ++j) pool += sizes[j];
    EXPECT_EQ(r.discriminator.steps, one_epoch(pool)) << "round " << k + 1;
  }
  // A freeze at accuracy 0 holds from the first round: D never moves.
  learner::GailOptions frozen = o;
  frozen.freeze_accuracy = 0.0;
  learner::GailTrainer still(short_ring_with_cameras(), frozen, ring_expert().inputs);
  const Eigen::VectorXd before = still.discriminator().parameters();
  EXPECT_EQ(still.step().discriminator.steps, 0u);
  EXPECT_EQ(still.discriminator().parameters(), before);
}

// The paper's released schedule (issue 28): D pretrained once, 500 full-batch steps after the first rollout, then
// frozen: its weights and Adam moments move in round 1 and never after, while the policy keeps learning.
TEST(GailTrainer, ADiscriminatorOfOneRoundLearnsInTheFirstIterationOnlyAndIsFrozenAfter) {
  learner::GailOptions o = options(8);
  o.trainer.rollouts_per_iteration = 1;
  o.discriminator.steps = 500;
  o.discriminator.minibatch = 1000000;  // the whole generated batch per step
  o.discriminator_rounds = 1;
  o.trainer.trpo.gamma = 0.0;
  learner::GailTrainer trainer(short_ring(), o, ring_expert().inputs);
  const Eigen::VectorXd initial = trainer.discriminator().parameters();
  EXPECT_EQ(trainer.step().discriminator.steps, 500u);
  const Eigen::VectorXd pretrained = trainer.discriminator().parameters();
  EXPECT_NE(pretrained, initial);
  const std::uint64_t policy_after_one = trainer.generator().weight_hash();
  for (int k = 0; k < 2; ++k) EXPECT_EQ(trainer.step().discriminator.steps, 0u) << "round " << k + 2;
  EXPECT_EQ(trainer.discriminator().parameters(), pretrained);
  EXPECT_NE(trainer.generator().weight_hash(), policy_after_one) << "the policy still learns";
  // Every round otherwise.
  learner::GailOptions every = o;
  every.discriminator_rounds = 0;
  learner::GailTrainer moving(short_ring(), every, ring_expert().inputs);
  moving.step();
  const Eigen::VectorXd first = moving.discriminator().parameters();
  EXPECT_EQ(moving.step().discriminator.steps, 500u);
  EXPECT_NE(moving.discriminator().parameters(), first);
}

}  // namespace
