// The released ImIn-GAIL discriminator: the expert's released rows of hand-made sparse points (each point doubled
// with dt 0, and per later point of a (vehicle, lane) group the group's first and last with the step since the point
// before), the generator's rows [x, x, 0], and the gradients of the joint loss (both classes' cross-entropy and the
// reconstruction error of the generated rows) against central differences in every parameter of both networks.
#include "learner/nets/reconstruction_discriminator.hpp"

#include <gtest/gtest.h>

#include "kernel/observation_features.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"

namespace {

learner::ExpertPoint point(std::uint32_t ordinal, std::uint32_t drivable, int t_s, double speed) {
  learner::ExpertPoint p;
  p.ordinal = ordinal;
  p.drivable = drivable;
  p.time_ms = t_s * 1000;
  p.next_speed_mps = speed;
  for (int f = 0; f < kernel::kFeatureCount; ++f) p.features[f] = static_cast<float>(t_s + 0.01 * f);
  return p;
}

TEST(ReconstructionDiscriminator, TheReleasedRowsDoubleEachPointAndPairEachGroupsEndsWithTheStepBefore) {
  learner::ExpertTrajectories e;
  // Vehicle 0: lane 3 at 0, 2 and 5 s, then lane 4 at 7 s.
  e.points = {point(0, 3, 0, 2.0), point(0, 3, 2, 4.0), point(0, 3, 5, 6.0), point(0, 4, 7, 8.0)};
  const Eigen::MatrixXd rows = learner::released_interpolation_rows(e, 20.0);
  const Eigen::Index K = kernel::kFeatureCount + 1;
  ASSERT_EQ(rows.rows(), 2 * K + 1);
  ASSERT_EQ(rows.cols(), 6);  // lane 3: 3 doubled + 2 paired; lane 4: 1 doubled
  // Lane 3's doubled rows first, in time order: [x, x, 0], x's action next speed / 20.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(rows.col(k).head(K), rows.col(k).segment(K, K));
    EXPECT_EQ(rows(2 * K, k), 0.0);
  }
  EXPECT_DOUBLE_EQ(rows(K - 1, 1), 0.2);
  EXPECT_FLOAT_EQ(static_cast<float>(rows(0, 2)), 5.0f);
  // Then its pairs: the group's first (0 s) and last (5 s) points, with 2 s and 3 s since the point before.
  for (int k = 3; k < 5; ++k) {
    EXPECT_EQ(rows.col(k).head(K), rows.col(0).head(K));
    EXPECT_EQ(rows.col(k).segment(K, K), rows.col(2).head(K));
  }
  EXPECT_EQ(rows(2 * K, 3), 2.0);
  EXPECT_EQ(rows(2 * K, 4), 3.0);
  // Lane 4's one point.
  EXPECT_DOUBLE_EQ(rows(K - 1, 5), 0.4);
  EXPECT_EQ(rows(2 * K, 5), 0.0);
  // The generator's rows.
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(K, 4);
  const Eigen::MatrixXd g = learner::generated_interpolation_rows(x);
  EXPECT_EQ(g.topRows(K), x);
  EXPECT_EQ(g.middleRows(K, K), x);
  EXPECT_TRUE(g.bottomRows(1).isZero());
}

TEST(ReconstructionDiscriminator, TheJointLossGradientsMatchCentralDifferencesInBothNetworks) {
  learner::ReconstructionDiscriminator net = learner::initial_reconstruction_discriminator(9, 6, 3);
  kernel::random::RandomStream stream(5, 1);
  Eigen::MatrixXd generated(9, 7), expert(9, 5);
  for (Eigen::Index k = 0; k < generated.size(); ++k) generated.data()[k] = kernel::random::standard_normal(stream);
  for (Eigen::Index k = 0; k < expert.size(); ++k) expert.data()[k] = 0.5 + kernel::random::standard_normal(stream);
  Eigen::VectorXd d_r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.reconstruction.parameter_count()));
  Eigen::VectorXd d_d = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.discriminator.parameter_count()));
  learner::reconstruction_discriminator_loss(net, generated, expert, &d_r, &d_d);
  const auto loss = [&] {
    return learner::reconstruction_discriminator_loss(net, generated, expert, nullptr, nullptr);
  };
  EXPECT_LT(imin_test::worst_against_central_differences(net.reconstruction.parameters(), d_r, loss), 1e-6);
  EXPECT_LT(imin_test::worst_against_central_differences(net.discriminator.parameters(), d_d, loss), 1e-6);
  EXPECT_GT(d_r.norm(), 0.0);
}

TEST(ReconstructionDiscriminator, TrainingTellsTheClassesApartAndReconstructsTheGeneratedRows) {
  learner::ReconstructionDiscriminator net = learner::initial_reconstruction_discriminator(9, 16, 4);
  kernel::random::RandomStream stream(6, 1);
  Eigen::MatrixXd generated(9, 200), expert(9, 150);
  for (Eigen::Index k = 0; k < generated.size(); ++k) generated.data()[k] = kernel::random::standard_normal(stream);
  for (Eigen::Index k = 0; k < expert.size(); ++k) expert.data()[k] = 1.5 + kernel::random::standard_normal(stream);
  learner::Adam r(net.reconstruction.parameter_count(), {}), d(net.discriminator.parameter_count(), {});
  kernel::random::RandomStream shuffle(7, 1);
  const double before = learner::reconstruction_discriminator_loss(net, generated, expert, nullptr, nullptr);
  const learner::DiscriminatorReport report =
      learner::train_reconstruction_discriminator(net, r, d, expert, generated, 300, 64, shuffle);
  EXPECT_EQ(report.steps, 300u);
  EXPECT_LT(report.loss, 0.5 * before);
  EXPECT_GT(report.expert_accuracy, 0.9);
  EXPECT_GT(report.generated_accuracy, 0.9);
  // No steps: nothing moves.
  const Eigen::VectorXd keep = net.discriminator.parameters();
  EXPECT_EQ(learner::train_reconstruction_discriminator(net, r, d, expert, generated, 0, 64, shuffle).steps, 0u);
  EXPECT_EQ(net.discriminator.parameters(), keep);
}

}  // namespace
