// Rollouts: every vehicle's points form one trajectory in time order, ending at its exit or at the time limit
// (with the features of the state after the cut for bootstrapping); the batch is bit-identical for 1 and 2
// threads; a worker steps without allocating after its first step.
#include "learner/rl/rollout.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "kernel/sim/sim_fixtures.hpp"
#include "learner/nets/float_mlp.hpp"
#include "support/allocation_counter.hpp"

namespace {

learner::FloatMlp test_policy() {
  learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 9, 1);
  policy.biases[2] = {1.0f, 0.5f};  // mean above one half: the vehicles drive
  return policy;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0);
}

TEST(Rollout, EachVehicleIsOneTrajectoryCutByTheTimeLimitOnTheRing) {
  const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, 60);
  const learner::FloatMlp policy = test_policy();
  learner::RolloutWorker worker(model);
  const learner::RolloutBatch batch = worker.run({learner::float_model(policy, 20.0f), true, 3}, 0);
  ASSERT_EQ(batch.trajectories.size(), 22u);
  ASSERT_EQ(batch.samples(), 22u * 60u);
  for (std::uint32_t k = 0; k < 22; ++k) {
    const learner::Trajectory& t = batch.trajectories[k];
    EXPECT_EQ(t.ordinal, k);
    EXPECT_EQ(t.first, k * 60u);
    EXPECT_EQ(t.count, 60u);
    EXPECT_EQ(t.end, kernel::TrajectoryEnd::time_limit);
    for (std::size_t s = t.first; s + 1 < t.first + t.count; ++s) {
      ASSERT_EQ(batch.time_ms[s] + 1000, batch.time_ms[s + 1]);
      ASSERT_GE(batch.route_m[s + 1], batch.route_m[s]);
    }
    // The state after the cut: its speed feature is the speed the last step ended with.
    EXPECT_EQ(batch.bootstrap_observations(1, k),
              static_cast<double>(static_cast<float>(batch.next_speeds_mps[t.first + t.count - 1]) / 20.0f));
  }
  for (const double a : batch.actions) {
    ASSERT_GT(a, 0.0);
    ASSERT_LT(a, 1.0);
  }
}

TEST(Rollout, AVehicleThatLeavesEndsItsTrajectoryAsAnExit) {
  const kernel::Model model = imin_test::model_of("intersection", kernel::DriverKind::policy, 200);
  const learner::FloatMlp policy = test_policy();
  learner::RolloutWorker worker(model);
  const learner::RolloutBatch batch = worker.run({learner::float_model(policy, 20.0f), true, 3}, 0);
  std::size_t exits = 0, cuts = 0, samples = 0;
  for (std::size_t k = 0; k < batch.trajectories.size(); ++k) {
    const learner::Trajectory& t = batch.trajectories[k];
    samples += t.count;
    if (t.end == kernel::TrajectoryEnd::exit) {
      ++exits;
      EXPECT_TRUE(batch.bootstrap_observations.col(static_cast<Eigen::Index>(k)).isZero());
    } else {
      ++cuts;
      EXPECT_EQ(batch.time_ms[t.first + t.count - 1], 199000);
    }
  }
  EXPECT_GT(exits, 5u);
  EXPECT_GT(cuts, 5u);
  EXPECT_EQ(samples, batch.samples());
}

TEST(Rollout, TheBatchIsBitIdenticalForOneAndTwoThreads) {
  const kernel::Model model = imin_test::model_of("intersection", kernel::DriverKind::policy, 120);
  const learner::FloatMlp policy = test_policy();
  const nn::Model network = learner::float_model(policy, 20.0f);
  const std::vector<std::uint64_t> seeds = {11, 12, 13};
  const learner::RolloutBatch one = learner::collect_rollouts(model, network, seeds, 1);
  const learner::RolloutBatch two = learner::collect_rollouts(model, network, seeds, 2);
  ASSERT_GT(one.samples(), 1000u);
  EXPECT_TRUE(same_bits(one.observations, two.observations));
  EXPECT_TRUE(same_bits(one.bootstrap_observations, two.bootstrap_observations));
  EXPECT_TRUE(same_bits(one.actions, two.actions));
  EXPECT_TRUE(same_bits(one.next_speeds_mps, two.next_speeds_mps));
  EXPECT_TRUE(same_bits(one.route_m, two.route_m));
  EXPECT_TRUE(same_bits(one.time_ms, two.time_ms));
  ASSERT_EQ(one.trajectories.size(), two.trajectories.size());
  for (std::size_t k = 0; k < one.trajectories.size(); ++k) {
    EXPECT_EQ(one.trajectories[k].rollout, two.trajectories[k].rollout);
    EXPECT_EQ(one.trajectories[k].first, two.trajectories[k].first);
    EXPECT_EQ(one.trajectories[k].ordinal, two.trajectories[k].ordinal);
  }
  // Rollouts in seed order; a different seed draws different actions.
  EXPECT_EQ(one.trajectories.front().rollout, 0u);
  EXPECT_EQ(one.trajectories.back().rollout, 2u);
  const learner::RolloutBatch other = learner::collect_rollouts(model, network, {11, 12, 14}, 2);
  EXPECT_FALSE(same_bits(one.actions, other.actions));
}

TEST(Rollout, AWorkerStepsWithoutAllocatingAfterItsFirstStep) {
  for (const char* scenario : {"ring", "intersection"}) {
    const kernel::Model model = imin_test::model_of(scenario, kernel::DriverKind::policy, 300);
    const learner::FloatMlp policy = test_policy();
    learner::RolloutWorker worker(model);
    for (std::uint64_t seed : {1u, 2u}) {
      worker.start({learner::float_model(policy, 20.0f), true, seed});
      ASSERT_TRUE(worker.step());
      std::size_t steps = 1;
      {
        imin_test::AllocationGuard no_allocation(scenario);
        while (worker.step()) ++steps;
      }
      EXPECT_EQ(steps, 300u) << scenario;
      EXPECT_GT(worker.finish(0).samples(), 0u);
    }
  }
}

}  // namespace
