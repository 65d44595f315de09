// GAIL's discriminator: the BCE gradient, and that of the regularised losses (entropy bonus, gradient penalty, the
// Wasserstein critic), against central differences (relative 1e-6); training on two distinguishable sets of samples
// separates them; a schedule of steps takes exactly that many; the reward -log(1 - D + 1e-8) rises with D and stays
// finite when D is 1, the rewards are those of the logits; the same shuffle stream gives the same weights.
#include "learner/nets/discriminator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"
#include "learner/nets/gradient_penalty.hpp"

namespace {

Eigen::MatrixXd samples(Eigen::Index cols, double shift, std::uint64_t stream) {
  kernel::random::RandomStream random(21, stream);
  Eigen::MatrixXd m(12, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < 12; ++r)
      m(r, c) = 0.3 * kernel::random::standard_normal(random) + (r == 11 ? shift : 0.0);
  }
  return m;
}

learner::TrainableMlp discriminator() {
  return learner::initial_trainable_mlp({12, 32, 32, 1}, nn::Activation::tanh, 4, 3);
}

TEST(Discriminator, BceGradientMatchesCentralDifferences) {
  learner::TrainableMlp d = discriminator();
  learner::DiscriminatorBatch batch;
  batch.inputs.resize(12, 40);
  batch.inputs << samples(20, 0.2, 1), samples(20, 0.8, 2);
  for (int k = 0; k < 40; ++k) batch.labels.push_back(k < 20 ? 0.0 : 1.0);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.parameter_count()));
  learner::discriminator_loss(d, batch, &gradient);
  const double worst = imin_test::worst_against_central_differences(
      d.parameters(), gradient, [&] { return learner::discriminator_loss(d, batch, nullptr); });
  EXPECT_LT(worst, 1e-6);
}

TEST(Discriminator, TrainingSeparatesDistinguishableSamplesDeterministically) {
  const Eigen::MatrixXd expert = samples(300, 0.2, 3), generated = samples(1000, 1.4, 4);  // actions 4 sd apart
  learner::TrainableMlp d = discriminator();
  learner::Adam adam(d.parameter_count(), {1e-3});
  kernel::random::RandomStream shuffle(5, 1);
  const learner::DiscriminatorReport report = learner::train_discriminator(d, adam, expert, generated, 10, 32, shuffle);
  EXPECT_EQ(report.steps, 10u * ((1000 + 31) / 32));
  EXPECT_GT(report.expert_accuracy, 0.95);  // the best threshold gets 97.7 %
  EXPECT_GT(report.generated_accuracy, 0.95);
  EXPECT_LT(report.loss, 0.15);
  learner::TrainableMlp again = discriminator();
  learner::Adam adam_again(again.parameter_count(), {1e-3});
  kernel::random::RandomStream shuffle_again(5, 1);
  learner::train_discriminator(again, adam_again, expert, generated, 10, 32, shuffle_again);
  EXPECT_EQ(again.parameters(), d.parameters());
  // The generator's reward is higher where the discriminator believes "expert".
  const std::vector<double> r_expert = learner::gail_rewards(d, expert),
                            r_generated = learner::gail_rewards(d, generated);
  double mean_e = 0.0, mean_g = 0.0;
  for (const double r : r_expert) mean_e += r / static_cast<double>(r_expert.size());
  for (const double r : r_generated) mean_g += r / static_cast<double>(r_generated.size());
  EXPECT_GT(mean_e, mean_g);
}

TEST(Discriminator, TheRewardIsMinusLogOfOneMinusDAndStaysFinite) {
  learner::TrainableMlp d(std::vector<learner::LayerShape>{{1, 1, nn::Activation::identity}});
  d.parameters() << 1.0, 0.0;  // logit = input
  Eigen::MatrixXd x(1, 3);
  x << -2.0, 0.0, 800.0;
  const std::vector<double> r = learner::gail_rewards(d, x);
  const std::vector<double> p = learner::discriminator_probabilities(d, x);
  EXPECT_NEAR(r[0], -std::log(1.0 - p[0] + 1e-8), 1e-12);
  EXPECT_NEAR(r[1], std::log(2.0), 1e-7);
  EXPECT_NEAR(r[2], -std::log(1e-8), 1e-9) << "D = 1 is capped by the epsilon";
  EXPECT_LT(r[0], r[1]);
}

learner::DiscriminatorBatch labelled_batch() {
  learner::DiscriminatorBatch batch;
  batch.inputs.resize(12, 40);
  batch.inputs << samples(20, 0.2, 1), samples(20, 0.8, 2);
  for (int k = 0; k < 40; ++k) batch.labels.push_back(k < 20 ? 0.0 : 1.0);
  batch.interpolates = 0.5 * (batch.inputs.leftCols(20) + batch.inputs.rightCols(20));
  return batch;
}

TEST(Discriminator, RegularisedLossGradientsMatchCentralDifferences) {
  const learner::DiscriminatorBatch batch = labelled_batch();
  using Objective = learner::DiscriminatorObjective;
  for (const learner::DiscriminatorRegularisers r :
       {learner::DiscriminatorRegularisers{Objective::cross_entropy, 0.3, 0.0},
        learner::DiscriminatorRegularisers{Objective::cross_entropy, 0.0, 10.0},
        learner::DiscriminatorRegularisers{Objective::cross_entropy, 1e-3, 10.0},
        learner::DiscriminatorRegularisers{Objective::wasserstein, 0.0, 2.0}}) {
    learner::TrainableMlp d = discriminator();
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.parameter_count()));
    const double loss = learner::discriminator_loss(d, batch, r, &gradient);
    EXPECT_EQ(loss, learner::discriminator_loss(d, batch, r, nullptr));
    const double worst = imin_test::worst_against_central_differences(
        d.parameters(), gradient, [&] { return learner::discriminator_loss(d, batch, r, nullptr); });
    EXPECT_LT(worst, 1e-6) << "entropy " << r.entropy_bonus << " penalty " << r.gradient_penalty;
  }
}

TEST(Discriminator, TheRegularisersChangeTheLossByTheirOwnTerms) {
  const learner::DiscriminatorBatch batch = labelled_batch();
  const learner::TrainableMlp d = discriminator();
  const double bce = learner::discriminator_loss(d, batch, nullptr);
  EXPECT_EQ(learner::discriminator_loss(d, batch, learner::DiscriminatorRegularisers{}, nullptr), bce);
  // The entropy bonus lowers the loss by c times the mean entropy, at most c log 2.
  learner::DiscriminatorRegularisers entropy;
  entropy.entropy_bonus = 0.5;
  const double with_entropy = learner::discriminator_loss(d, batch, entropy, nullptr);
  EXPECT_LT(with_entropy, bce);
  EXPECT_GE(with_entropy, bce - 0.5 * std::log(2.0) - 1e-12);
  // The penalty adds lambda times the penalty at the interpolates.
  learner::DiscriminatorRegularisers penalty;
  penalty.gradient_penalty = 10.0;
  EXPECT_NEAR(learner::discriminator_loss(d, batch, penalty, nullptr) - bce,
              10.0 * learner::input_gradient_penalty(d, batch.interpolates, 1.0, nullptr), 1e-12);
  // The critic's loss is the generated class's mean logit minus the expert class's.
  learner::DiscriminatorRegularisers critic;
  critic.objective = learner::DiscriminatorObjective::wasserstein;
  learner::MlpCache cache;
  const Eigen::MatrixXd& z = d.forward(batch.inputs, &cache);
  EXPECT_NEAR(learner::discriminator_loss(d, batch, critic, nullptr), z.leftCols(20).mean() - z.rightCols(20).mean(),
              1e-12);
}

TEST(Discriminator, AScheduleOfStepsTakesExactlyThatManyAndRewardsFollowTheLogits) {
  const Eigen::MatrixXd expert = samples(300, 0.2, 3), generated = samples(1000, 1.4, 4);
  learner::TrainableMlp d = discriminator();
  learner::Adam adam(d.parameter_count(), {1e-3});
  kernel::random::RandomStream shuffle(5, 1);
  learner::DiscriminatorSchedule schedule;
  schedule.steps = 7;
  schedule.minibatch = 64;
  schedule.regularisers.gradient_penalty = 10.0;
  const learner::DiscriminatorReport report =
      learner::train_discriminator(d, adam, expert, generated, schedule, shuffle);
  EXPECT_EQ(report.steps, 7u);
  EXPECT_EQ(adam.steps(), 7u);
  learner::MlpCache cache;
  const Eigen::MatrixXd& z = d.forward(generated, &cache);
  const std::vector<double> rewards = learner::gail_rewards(d, generated);
  for (Eigen::Index s = 0; s < z.cols(); ++s)
    ASSERT_EQ(rewards[static_cast<std::size_t>(s)], learner::gail_reward_of_logit(z(0, s)));
}

}  // namespace
