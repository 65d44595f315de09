// Behavioural cloning: both losses' gradients against central differences (relative 1e-6), and BC recovers the
// action of a known rule (the action a linear function of one feature) from its samples; BcTrainer resumed after
// epoch k from its checkpoint equals the uninterrupted run bit for bit, and refuses a checkpoint without its parts,
// of another seed or input width.
#include "learner/methods/behavioural_cloning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"
#include "learner/distributions/beta_distribution.hpp"
#include "learner/distributions/beta_policy.hpp"

namespace {

struct Data {
  Eigen::MatrixXd observations;
  std::vector<double> actions;
};

// Actions 0.2 + 0.6 * feature 1 (own speed), with a little noise.
Data rule_data(Eigen::Index n) {
  kernel::random::RandomStream random(31, 1);
  Data d;
  d.observations.resize(11, n);
  for (Eigen::Index s = 0; s < n; ++s) {
    for (Eigen::Index f = 0; f < 11; ++f) d.observations(f, s) = kernel::random::uniform01(random);
    d.actions.push_back(
        learner::clamp_action(0.2 + 0.6 * d.observations(1, s) + 0.02 * kernel::random::standard_normal(random)));
  }
  return d;
}

TEST(BehaviouralCloning, BothLossGradientsMatchCentralDifferences) {
  const Data d = rule_data(30);
  for (const learner::BcLoss loss : {learner::BcLoss::beta_likelihood, learner::BcLoss::mean_squared_error}) {
    learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 16, 16, 2}, nn::Activation::tanh, 2, 1);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy.parameter_count()));
    learner::bc_loss(policy, d.observations, d.actions, loss, &gradient);
    const double worst = imin_test::worst_against_central_differences(policy.parameters(), gradient, [&] {
      return learner::bc_loss(policy, d.observations, d.actions, loss, nullptr);
    });
    EXPECT_LT(worst, 1e-6) << "loss " << static_cast<int>(loss);
  }
}

TEST(BehaviouralCloning, RecoversAKnownRuleFromItsSamples) {
  const Data d = rule_data(2000);
  for (const learner::BcLoss loss : {learner::BcLoss::beta_likelihood, learner::BcLoss::mean_squared_error}) {
    learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 2, 1);
    learner::Adam adam(policy.parameter_count(), {1e-3});
    kernel::random::RandomStream shuffle(3, 1);
    learner::BcOptions options;
    options.loss = loss;
    options.epochs = 20;
    learner::train_bc(policy, adam, d.observations, d.actions, options, shuffle);
    learner::MlpCache cache;
    policy.forward(d.observations, &cache);
    double sq = 0.0;
    const std::vector<learner::BetaParams> heads = learner::beta_params_of(cache);
    for (std::size_t s = 0; s < heads.size(); ++s) {
      const double e = learner::beta_mean(heads[s]) - (0.2 + 0.6 * d.observations(1, static_cast<Eigen::Index>(s)));
      sq += e * e;
    }
    EXPECT_LT(std::sqrt(sq / static_cast<double>(heads.size())), 0.03) << "loss " << static_cast<int>(loss);
  }
}

TEST(BehaviouralCloning, AResumedTrainerEqualsTheUninterruptedOne) {
  const Data d = rule_data(300);
  learner::BcTrainer whole(d.observations, d.actions, {}, 5, {16, 16});
  for (int k = 0; k < 4; ++k) whole.epoch();
  learner::BcTrainer first(d.observations, d.actions, {}, 5, {16, 16});
  first.epoch();
  first.epoch();
  const learner::Checkpoint saved = first.checkpoint();
  EXPECT_EQ(saved.method, "bc");
  learner::BcTrainer resumed(d.observations, d.actions, {}, 5, {16, 16});
  ASSERT_TRUE(resumed.restore(saved).ok());
  EXPECT_EQ(resumed.epochs_done(), 2u);
  resumed.epoch();
  resumed.epoch();
  EXPECT_EQ(resumed.policy()->parameters(), whole.policy()->parameters());
  learner::BcTrainer other_seed(d.observations, d.actions, {}, 6, {16, 16});
  for (int k = 0; k < 4; ++k) other_seed.epoch();
  EXPECT_NE(other_seed.policy()->parameters(), whole.policy()->parameters());

  learner::BcTrainer seed_six(d.observations, d.actions, {}, 6, {16, 16});
  EXPECT_EQ(seed_six.restore(saved).error().message, "the checkpoint was made with seed 5; expected 6");
  learner::Checkpoint without_adam = saved;
  without_adam.parts.erase(without_adam.parts.begin() + 1);
  EXPECT_EQ(resumed.restore(without_adam).error().message, "the checkpoint has no Adam state 'policy.adam'");
  const Data narrow{d.observations.topRows(10), d.actions};
  learner::BcTrainer ten_inputs(narrow.observations, narrow.actions, {}, 5, {16, 16});
  EXPECT_EQ(ten_inputs.restore(saved).error().message, "the checkpoint's policy takes 11 inputs; this run's are 10");
}

}  // namespace
