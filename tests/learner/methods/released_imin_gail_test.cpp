// The paper's released ImIn-GAIL on the ring's sparse IDM expert: its discriminator learns from the released rows of
// the expert's sightings in the first iteration only, then neither of its networks moves while the policy learns;
// every generated point is rewarded from D(R([x, x, 0])).
#include "learner/methods/released_imin_gail.hpp"

#include <gtest/gtest.h>

#include "kernel/sim/sim_fixtures.hpp"
#include "learner/ring_expert.hpp"

namespace {

TEST(ReleasedImInGail, TheDiscriminatorLearnsInTheFirstIterationOnlyAndIsFrozenAfter) {
  static const imin_test::RingExpert expert = imin_test::simulate_ring_expert(60);
  const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, 30, imin_test::ring_cameras());
  learner::ReleasedImInGailOptions o;
  o.trainer.seed = 4;
  o.trainer.trpo.gamma = 0.0;
  o.steps = 20;
  o.minibatch = 64;
  o.rounds = 1;
  const Eigen::MatrixXd rows = learner::released_interpolation_rows(expert.sparse, 20.0);
  ASSERT_GT(rows.cols(), static_cast<Eigen::Index>(expert.sparse.points.size()));  // doubled points and pairs
  learner::ReleasedImInGail trainer(model, o, rows);
  const Eigen::VectorXd d0 = trainer.network().discriminator.parameters();
  trainer.iterate();
  const Eigen::VectorXd d1 = trainer.network().discriminator.parameters();
  const Eigen::VectorXd r1 = trainer.network().reconstruction.parameters();
  EXPECT_NE(d1, d0);
  const std::uint64_t policy = trainer.generator().weight_hash();
  for (int k = 0; k < 2; ++k) trainer.iterate();
  EXPECT_EQ(trainer.network().discriminator.parameters(), d1);
  EXPECT_EQ(trainer.network().reconstruction.parameters(), r1);
  EXPECT_NE(trainer.generator().weight_hash(), policy) << "the policy still learns";
  // Every round otherwise.
  o.rounds = 0;
  learner::ReleasedImInGail moving(model, o, rows);
  moving.iterate();
  const Eigen::VectorXd first = moving.network().discriminator.parameters();
  moving.iterate();
  EXPECT_NE(moving.network().discriminator.parameters(), first);
}

}  // namespace
