// GAE: lambda = 1 gives the discounted return minus the value, lambda = 0 the one-step TD error; an exit stops
// the return while a time-limit cut bootstraps from the value after it; standardising gives mean 0, deviation 1.
#include "learner/rl/advantage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

const std::vector<double> kRewards = {1.0, -0.5, 2.0, 0.25, 3.0};
const std::vector<double> kValues = {0.4, 1.1, -0.3, 0.9, 2.2};

TEST(Advantage, LambdaOneIsTheDiscountedReturnMinusTheValue) {
  const double gamma = 0.9;
  for (const auto end : {learner::TrajectoryEnd::exit, learner::TrajectoryEnd::time_limit}) {
    const double bootstrap = 5.0;
    const learner::Advantages a = learner::generalized_advantages(kRewards, kValues, end, bootstrap, gamma, 1.0);
    for (std::size_t t = 0; t < kRewards.size(); ++t) {
      double ret = 0.0, discount = 1.0;
      for (std::size_t k = t; k < kRewards.size(); ++k) {
        ret += discount * kRewards[k];
        discount *= gamma;
      }
      if (end == learner::TrajectoryEnd::time_limit) ret += discount * bootstrap;
      EXPECT_NEAR(a.advantage[t], ret - kValues[t], 1e-12) << "t " << t;
      EXPECT_NEAR(a.value_target[t], ret, 1e-12);
    }
  }
}

TEST(Advantage, LambdaZeroIsTheOneStepTemporalDifference) {
  const double gamma = 0.99;
  const learner::Advantages a =
      learner::generalized_advantages(kRewards, kValues, learner::TrajectoryEnd::exit, 123.0, gamma, 0.0);
  for (std::size_t t = 0; t + 1 < kRewards.size(); ++t) {
    EXPECT_NEAR(a.advantage[t], kRewards[t] + gamma * kValues[t + 1] - kValues[t], 1e-12);
  }
  EXPECT_NEAR(a.advantage.back(), kRewards.back() - kValues.back(), 1e-12) << "an exit adds no value after it";
}

TEST(Advantage, StandardizedHasMeanZeroAndDeviationOne) {
  std::vector<double> v = {3.0, -1.0, 4.0, 1.5, 9.0, 2.0};
  learner::standardize(v);
  double mean = 0.0, square = 0.0;
  for (const double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (const double x : v) square += (x - mean) * (x - mean);
  EXPECT_NEAR(mean, 0.0, 1e-15);
  EXPECT_NEAR(std::sqrt(square / static_cast<double>(v.size())), 1.0, 1e-15);
  std::vector<double> flat = {2.0, 2.0};
  learner::standardize(flat);
  EXPECT_EQ(flat[0], 0.0);
}

}  // namespace
