// GAIL's discriminator: the BCE gradient against central differences (relative 1e-6); training on two
// distinguishable sets of samples separates them; the reward -log(1 - D + 1e-8) rises with D and stays finite when
// D is 1; the same shuffle stream gives the same weights.
#include "learner/nets/discriminator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"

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

}  // namespace
