// The shared remedies of the adversarial methods: observation matching keeps exactly the sighted points for D,
// sighted rewards are 0 elsewhere, the logit reward is D's logit (negative where D says "generated") while GAIL's is
// always positive, and a warm start lowers the behavioural-cloning loss on the expert's points (0 epochs: the same
// policy).
#include "learner/methods/adversarial_options.hpp"

#include <gtest/gtest.h>

#include "learner/methods/behavioural_cloning.hpp"
#include "learner/ring_expert.hpp"

namespace {

learner::RolloutBatch batch_with_sightings() {
  learner::RolloutBatch b;
  b.observations = Eigen::MatrixXd::Zero(2, 5);
  for (Eigen::Index c = 0; c < 5; ++c) b.observations(0, c) = static_cast<double>(c);
  b.actions = {0.1, 0.2, 0.3, 0.4, 0.5};
  b.sighted = {0, 1, 0, 0, 1};
  return b;
}

TEST(AdversarialOptions, ObservationMatchingKeepsTheSightedPointsInOrder) {
  const learner::RolloutBatch b = batch_with_sightings();
  learner::AdversarialOptions plain;
  EXPECT_EQ(learner::generated_class(b.observations, b, plain), b.observations);
  learner::AdversarialOptions matched;
  matched.observation_matched = true;
  const Eigen::MatrixXd kept = learner::generated_class(b.observations, b, matched);
  ASSERT_EQ(kept.cols(), 2);
  EXPECT_EQ(kept(0, 0), 1.0);
  EXPECT_EQ(kept(0, 1), 4.0);
}

TEST(AdversarialOptions, RewardsByFormAndWhereTheCamerasSee) {
  const learner::RolloutBatch b = batch_with_sightings();
  Eigen::MatrixXd z(1, 5);
  z << -3.0, -1.0, 0.0, 2.0, 5.0;
  learner::AdversarialOptions gail;
  const std::vector<double> r_gail = learner::adversarial_rewards(z, b, gail);
  for (const double r : r_gail) EXPECT_GT(r, 0.0) << "-log(1 - D) is always positive";
  EXPECT_NEAR(r_gail[2], std::log(2.0), 1e-7);
  learner::AdversarialOptions logit;
  logit.reward = learner::RewardForm::logit;
  const std::vector<double> r_logit = learner::adversarial_rewards(z, b, logit);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(r_logit[static_cast<std::size_t>(k)], z(0, k));
  learner::AdversarialOptions sighted = gail;
  sighted.sighted_rewards = true;
  const std::vector<double> r_sighted = learner::adversarial_rewards(z, b, sighted);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(r_sighted[k], b.sighted[k] != 0 ? r_gail[k] : 0.0);
}

TEST(AdversarialOptions, AWarmStartLowersTheCloningLossAndZeroEpochsChangeNothing) {
  const learner::ExpertTrajectories expert = imin_test::simulate_ring_expert(60).sparse;
  const learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 3, 1);
  const auto loss = [&](const learner::TrainableMlp& p) {
    return learner::bc_loss(p, expert.observations(), expert.actions(20.0), learner::BcLoss::beta_likelihood, nullptr);
  };
  EXPECT_EQ(learner::warm_started_policy(policy, expert, 20.0, 0, 1).parameters(), policy.parameters());
  const learner::TrainableMlp warmed = learner::warm_started_policy(policy, expert, 20.0, 5, 1);
  EXPECT_LT(loss(warmed), loss(policy) - 0.1);
  EXPECT_EQ(learner::warm_started_policy(policy, expert, 20.0, 5, 1).parameters(), warmed.parameters());
  EXPECT_NE(learner::warm_started_policy(policy, expert, 20.0, 5, 2).parameters(), warmed.parameters());
  EXPECT_NE(learner::warm_started_policy(policy, expert, 20.0, 5, 1, 1e-4).parameters(), warmed.parameters())
      << "the learning rate is used";
}

}  // namespace
