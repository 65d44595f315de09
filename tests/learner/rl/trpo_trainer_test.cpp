// TRPO end to end on a task whose optimum is known: every vehicle of the ring is rewarded for driving at a target
// speed, r = 1 - ((v' - v*) / v*)^2 per step, so the best return is one per step. The Beta mean of the trained
// policy must come within 5 % of it in a fixed budget, no accepted step may exceed the KL bound, and the run must be
// a function of its seed only: the same weight hash for the same seed, another for another seed, the same for 1
// and 2 threads, the same when resumed from a checkpoint, and a pinned golden hash.
#include "learner/rl/trpo_trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "kernel/sim/sim_fixtures.hpp"

namespace {

constexpr double kTargetSpeed = 4.0;  // m/s: action 0.2 of the 20 m/s scale, far from the initial mean 0.5
constexpr int kSeconds = 60;

void target_speed_reward(learner::RolloutBatch& batch) {
  for (std::size_t s = 0; s < batch.samples(); ++s) {
    const double e = (batch.next_speeds_mps[s] - kTargetSpeed) / kTargetSpeed;
    batch.rewards[s] = 1.0 - e * e;
  }
}

const kernel::Model& ring_model() {
  static const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, kSeconds);
  return model;
}

learner::TrainerOptions small_options(std::uint64_t seed, int threads) {
  learner::TrainerOptions options;
  options.seed = seed;
  options.rollouts_per_iteration = 2;
  options.threads = threads;
  return options;
}

// The mean return of the policy's Beta mean (evaluation mode) over one run.
double evaluation_return(const learner::TrpoTrainer& trainer) {
  const learner::FloatMlp policy = trainer.float_policy();
  learner::RolloutWorker worker(ring_model());
  learner::RolloutBatch batch = worker.run({learner::float_model(policy, 20.0f), false, 0}, 0);
  target_speed_reward(batch);
  return learner::mean_return(batch);
}

TEST(TrpoTrainer, LearnsTheTargetSpeedOfTheRingToWithinFivePercentOfTheOptimum) {
  learner::TrpoTrainer trainer(ring_model(), small_options(1, 2), target_speed_reward);
  const double optimum = kSeconds;  // one per step
  const double start = evaluation_return(trainer);
  double best = start;
  double worst_kl = 0.0;
  int accepted = 0;
  for (int k = 0; k < 40; ++k) {
    const learner::TrpoIterationReport r = trainer.iterate();
    if (r.update.accepted) {
      ++accepted;
      worst_kl = std::max(worst_kl, r.update.kl);
    }
    EXPECT_LE(r.update.kl, trainer.options().trpo.max_kl) << "iteration " << r.iteration;
    if (k % 5 == 4) {
      best = std::max(best, evaluation_return(trainer));
      std::printf(
          "iteration %llu: sampled return %.2f, evaluation %.2f, kl %.5f, steps %d, entropy %.3f, value loss %.3f\n",
          static_cast<unsigned long long>(r.iteration), r.mean_return, evaluation_return(trainer), r.update.kl,
          r.update.line_search_steps, r.update.entropy, r.update.value_loss);
    }
  }
  const double final_return = evaluation_return(trainer);
  std::printf("start %.3f, final %.3f of optimum %.1f; %d accepted steps, worst KL %.5f\n", start, final_return,
              optimum, accepted, worst_kl);
  EXPECT_LT(start, 0.5 * optimum) << "the task must not be solved at the start";
  EXPECT_GE(final_return, 0.95 * optimum);
  EXPECT_GT(accepted, 30);
}

// A short run for the determinism tests: 30 s of ring, 2 rollouts per iteration.
const kernel::Model& short_ring() {
  static const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, 30);
  return model;
}

std::uint64_t hash_after(int iterations, std::uint64_t seed, int threads) {
  learner::TrpoTrainer trainer(short_ring(), small_options(seed, threads), target_speed_reward);
  for (int k = 0; k < iterations; ++k) trainer.iterate();
  return trainer.weight_hash();
}

TEST(TrpoTrainer, TheWeightsAreAFunctionOfTheSeedOnlyWhateverTheThreadCount) {
  const std::uint64_t one_thread = hash_after(3, 7, 1);
  EXPECT_EQ(one_thread, hash_after(3, 7, 1)) << "the same seed";
  EXPECT_EQ(one_thread, hash_after(3, 7, 2)) << "two threads";
  EXPECT_NE(one_thread, hash_after(3, 8, 1)) << "another seed";
  EXPECT_NE(one_thread, hash_after(2, 7, 1)) << "another iteration count";
}

// The golden hash of a short training run. It changes when the order of any sum, a random stream or an
// elementary function changes; if that was intended, regenerate it with
//   build/release/tests/learner_tests --gtest_filter=TrpoTrainer.GoldenWeightHash
// (the failure prints the new value) and say why in the commit.
TEST(TrpoTrainer, GoldenWeightHash) {
  const std::uint64_t hash = hash_after(3, 7, 2);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  EXPECT_STREQ(text, "24927a57041c0779");
}

TEST(TrpoTrainer, AResumedRunEqualsTheUninterruptedOne) {
  learner::TrpoTrainer uninterrupted(short_ring(), small_options(7, 2), target_speed_reward);
  for (int k = 0; k < 4; ++k) uninterrupted.iterate();

  const std::string path = (std::filesystem::temp_directory_path() / "imin_trpo_resume_test.ckpt").string();
  {
    learner::TrpoTrainer first(short_ring(), small_options(7, 2), target_speed_reward);
    first.iterate();
    first.iterate();
    ASSERT_TRUE(learner::save_checkpoint(path, first.checkpoint()).ok());
  }
  const kernel::Expected<learner::Checkpoint> loaded = learner::load_checkpoint(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded.value().iteration, 2u);
  learner::TrpoTrainer resumed(short_ring(), small_options(7, 1), target_speed_reward);  // threads may differ
  ASSERT_TRUE(resumed.restore(loaded.value()).ok());
  resumed.iterate();
  resumed.iterate();
  EXPECT_EQ(resumed.iteration(), 4u);
  EXPECT_EQ(resumed.weight_hash(), uninterrupted.weight_hash());
  std::filesystem::remove(path);
}

TEST(TrpoTrainer, RestoreRefusesACheckpointOfOtherNetworksOrAnotherSeed) {
  learner::TrpoTrainer trainer(short_ring(), small_options(7, 1), target_speed_reward);
  learner::TrainerOptions wide = small_options(7, 1);
  wide.hidden = {64, 64};
  learner::TrpoTrainer other(short_ring(), wide, target_speed_reward);
  const kernel::Expected<void> shape = trainer.restore(other.checkpoint());
  ASSERT_FALSE(shape.ok());
  EXPECT_EQ(shape.error().message, "the checkpoint's policy layer 0 has 64 tanh outputs; this run's has 32 tanh");
  learner::TrpoTrainer seeded(short_ring(), small_options(9, 1), target_speed_reward);
  const kernel::Expected<void> seed = trainer.restore(seeded.checkpoint());
  ASSERT_FALSE(seed.ok());
  EXPECT_EQ(seed.error().message, "the checkpoint was made with seed 9; expected 7");
}

// The paper's released schedule (issue 28): the first iteration rolls out the whole run and updates nothing; each
// later one rolls the run out to the end of its window and updates on that window's points only, the windows in
// turn, those that end before the run does (60 s in windows of 25 s: [0, 25), [25, 50), then [0, 25) again; the
// last 10 s, after the released code's last update, are never trained on).
TEST(TrpoTrainer, OnTheReleasedScheduleTheFirstRolloutIsWholeWithoutAnUpdateThenWindowByWindow) {
  std::vector<std::pair<std::int64_t, std::int64_t>> spans;
  const auto reward = [&spans](learner::RolloutBatch& batch) {
    target_speed_reward(batch);
    const auto [low, high] = std::minmax_element(batch.time_ms.begin(), batch.time_ms.end());
    spans.emplace_back(*low, *high);
  };
  learner::TrainerOptions options = small_options(3, 1);
  options.window_ms = 25000;
  learner::TrpoTrainer trainer(ring_model(), options, reward);
  EXPECT_EQ(trainer.windows(), 2u);
  const std::uint64_t initial = trainer.weight_hash();
  trainer.iterate();
  EXPECT_EQ(trainer.weight_hash(), initial) << "no update on the first, whole, rollout";
  for (int k = 0; k < 4; ++k) trainer.iterate();
  EXPECT_NE(trainer.weight_hash(), initial);
  ASSERT_EQ(spans.size(), 5u);
  EXPECT_EQ(spans[0], std::make_pair(std::int64_t{0}, std::int64_t{kSeconds * 1000 - 1000}));
  const std::vector<std::pair<std::int64_t, std::int64_t>> windows = {
      {0, 24000}, {25000, 49000}, {0, 24000}, {25000, 49000}};
  for (std::size_t k = 0; k < windows.size(); ++k) EXPECT_EQ(spans[k + 1], windows[k]) << "window " << k;
}

}  // namespace
