// TRPO's parts: the surrogate's and the value loss's gradients against central differences (relative error below
// 1e-6), an update that stays within the KL bound and raises the surrogate, and a line search forced to fail that
// leaves the policy's weights bit-identical; several policy steps per batch, each within the bound from where the
// last ended, raise the surrogate further than one; a bootstrapped exit takes the value at its last point.
#include "learner/rl/trpo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"
#include "learner/distributions/beta_policy.hpp"

namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t stream, double scale = 1.0) {
  kernel::random::RandomStream random(11, stream);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = scale * kernel::random::standard_normal(random);
  }
  return m;
}

// A synthetic batch: 3 trajectories of random observations, actions drawn from the policy, random rewards.
learner::RolloutBatch synthetic_batch(const learner::TrainableMlp& policy, std::size_t per_trajectory) {
  learner::RolloutBatch batch;
  const std::size_t n = 3 * per_trajectory;
  batch.observations = random_matrix(11, static_cast<Eigen::Index>(n), 1, 0.5);
  learner::MlpCache cache;
  policy.forward(batch.observations, &cache);
  kernel::random::RandomStream random(11, 2);
  for (const learner::BetaParams& p : learner::beta_params_of(cache)) {
    batch.actions.push_back(kernel::random::beta_variate(random, p.alpha, p.beta));
    // Reward: high for small actions, so a better policy exists.
    batch.rewards.push_back(1.0 - 2.0 * batch.actions.back() + 0.1 * kernel::random::standard_normal(random));
  }
  const kernel::TrajectoryEnd ends[3] = {kernel::TrajectoryEnd::exit, kernel::TrajectoryEnd::time_limit,
                                         kernel::TrajectoryEnd::time_limit};
  for (std::uint32_t t = 0; t < 3; ++t)
    batch.trajectories.push_back({0, t, t * per_trajectory, per_trajectory, ends[t]});
  batch.bootstrap_observations = random_matrix(11, 3, 3, 0.5);
  return batch;
}

TEST(Trpo, SurrogateGradientMatchesCentralDifferences) {
  learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 16, 16, 2}, nn::Activation::tanh, 5, 1);
  const learner::RolloutBatch batch = synthetic_batch(policy, 20);
  learner::MlpCache cache;
  policy.forward(batch.observations, &cache);
  std::vector<double> old_log_prob;
  for (std::size_t s = 0; s < batch.samples(); ++s) {
    old_log_prob.push_back(learner::beta_log_prob(learner::beta_params_of(cache)[s], batch.actions[s]));
  }
  std::vector<double> advantages(batch.rewards);
  // Away from the old policy, where the ratio is not 1.
  policy.parameters() += random_matrix(static_cast<Eigen::Index>(policy.parameter_count()), 1, 4, 0.05);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy.parameter_count()));
  learner::trpo_surrogate(policy, batch.observations, batch.actions, old_log_prob, advantages, &gradient);
  const double worst = imin_test::worst_against_central_differences(policy.parameters(), gradient, [&] {
    return learner::trpo_surrogate(policy, batch.observations, batch.actions, old_log_prob, advantages, nullptr);
  });
  EXPECT_LT(worst, 1e-6);
}

TEST(Trpo, ValueLossGradientMatchesCentralDifferences) {
  learner::TrainableMlp value = learner::initial_trainable_mlp({11, 16, 16, 1}, nn::Activation::tanh, 6, 2);
  const Eigen::MatrixXd x = random_matrix(11, 50, 5, 0.5);
  std::vector<double> targets;
  for (Eigen::Index s = 0; s < 50; ++s) targets.push_back(std::sin(static_cast<double>(s)));
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(value.parameter_count()));
  learner::value_loss(value, x, targets, &gradient);
  const double worst = imin_test::worst_against_central_differences(
      value.parameters(), gradient, [&] { return learner::value_loss(value, x, targets, nullptr); });
  EXPECT_LT(worst, 1e-6);
}

TEST(Trpo, AnUpdateRaisesTheSurrogateWithinTheKlBoundAndFitsTheValue) {
  learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  learner::TrainableMlp value = learner::initial_trainable_mlp({11, 32, 32, 1}, nn::Activation::tanh, 5, 2);
  learner::Adam adam(value.parameter_count(), {});
  const learner::RolloutBatch batch = synthetic_batch(policy, 200);
  kernel::random::RandomStream shuffle(1, 1);
  const learner::TrpoOptions options;
  const learner::TrpoReport report = learner::trpo_update(policy, value, adam, batch, options, shuffle);
  ASSERT_TRUE(report.accepted);
  EXPECT_GT(report.surrogate_gain, 0.0);
  EXPECT_LE(report.kl, options.max_kl);
  EXPECT_GT(report.kl, 0.0);
  EXPECT_GE(report.line_search_steps, 1);
  EXPECT_LT(report.value_loss, report.value_loss_before);
  EXPECT_GT(report.entropy, -10.0);
  EXPECT_EQ(adam.steps(), 5u * ((batch.samples() + 63) / 64)) << "5 epochs of minibatch 64";
}

TEST(Trpo, AFailedLineSearchLeavesTheWeightsBitIdentical) {
  learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  learner::TrainableMlp value = learner::initial_trainable_mlp({11, 32, 32, 1}, nn::Activation::tanh, 5, 2);
  learner::Adam adam(value.parameter_count(), {});
  const learner::RolloutBatch batch = synthetic_batch(policy, 200);
  const Eigen::VectorXd before = policy.parameters();
  kernel::random::RandomStream shuffle(1, 1);
  learner::TrpoOptions options;
  options.min_surrogate_gain = HUGE_VAL;  // no step can be good enough
  const learner::TrpoReport report = learner::trpo_update(policy, value, adam, batch, options, shuffle);
  EXPECT_FALSE(report.accepted);
  EXPECT_EQ(report.line_search_steps, options.line_search_halvings + 1) << "every halving was tried";
  EXPECT_EQ(report.kl, 0.0);
  ASSERT_EQ(policy.parameters().size(), before.size());
  EXPECT_EQ(
      std::memcmp(policy.parameters().data(), before.data(), sizeof(double) * static_cast<std::size_t>(before.size())),
      0);
}

TEST(Trpo, SeveralPolicyStepsEachStayWithinTheBoundAndRaiseTheSurrogateFurther) {
  learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  learner::TrainableMlp value = learner::initial_trainable_mlp({11, 32, 32, 1}, nn::Activation::tanh, 5, 2);
  const learner::RolloutBatch batch = synthetic_batch(policy, 200);
  learner::TrpoOptions one;
  learner::TrpoOptions three = one;
  three.policy_steps = 3;
  learner::TrainableMlp p1 = policy, v1 = value, p3 = policy, v3 = value;
  learner::Adam a1(value.parameter_count(), {}), a3(value.parameter_count(), {});
  kernel::random::RandomStream s1(1, 1), s3(1, 1);
  const learner::TrpoReport r1 = learner::trpo_update(p1, v1, a1, batch, one, s1);
  const learner::TrpoReport r3 = learner::trpo_update(p3, v3, a3, batch, three, s3);
  EXPECT_EQ(r1.policy_steps_accepted, 1);
  EXPECT_EQ(r3.policy_steps_accepted, 3);
  EXPECT_GT(r3.surrogate_gain, r1.surrogate_gain);
  EXPECT_GT(r3.kl, r1.kl) << "KL from the sampling policy after all steps";
  EXPECT_LE(r3.kl, 9.0 * three.max_kl);
  // The first of the three steps is the single step: replaying it from the same start gives its weights.
  learner::TrpoOptions first = three;
  first.policy_steps = 1;
  learner::TrainableMlp again = policy, v_again = value;
  learner::Adam a_again(value.parameter_count(), {});
  kernel::random::RandomStream s_again(1, 1);
  learner::trpo_update(again, v_again, a_again, batch, first, s_again);
  EXPECT_EQ(again.parameters(), p1.parameters());
  EXPECT_NE(p3.parameters(), p1.parameters());
}

TEST(Trpo, ABootstrappedExitTakesTheValueAtItsLastPoint) {
  const learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, 5, 1);
  learner::TrainableMlp value = learner::initial_trainable_mlp({11, 8, 1}, nn::Activation::tanh, 5, 2);
  value.parameters()[static_cast<Eigen::Index>(value.parameter_count() - 1)] = 3.0;  // values far from 0
  const learner::RolloutBatch batch = synthetic_batch(policy, 10);                   // trajectory 0 ends by an exit
  learner::TrpoOptions terminal;
  learner::TrpoOptions bootstrapped;
  bootstrapped.bootstrap_exits = true;
  std::vector<double> adv_t, target_t, adv_b, target_b;
  learner::advantages_of(value, batch, terminal, &adv_t, &target_t);
  learner::advantages_of(value, batch, bootstrapped, &adv_b, &target_b);
  learner::MlpCache cache;
  const Eigen::MatrixXd v = value.forward(batch.observations, &cache);
  // The exit's last target: r + gamma * 0, or r + gamma * V(last point).
  EXPECT_NEAR(target_t[9], batch.rewards[9], 1e-12);
  EXPECT_NEAR(target_b[9], batch.rewards[9] + terminal.gamma * v(0, 9), 1e-12);
  for (std::size_t s = 10; s < 30; ++s) ASSERT_EQ(target_t[s], target_b[s]) << "time-limit cuts are unchanged";
}

}  // namespace
