// The running reward scale: the first batch sets the moments, so its rewards come out with deviation 1; later
// batches blend in at rate 0.01; rewards are clipped to +-100; the state restores to the same scaling.
#include "learner/rl/reward_scale.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

double deviation(const std::vector<double>& v) {
  double mean = 0.0, sq = 0.0;
  for (const double x : v) mean += x / static_cast<double>(v.size());
  for (const double x : v) sq += (x - mean) * (x - mean) / static_cast<double>(v.size());
  return std::sqrt(sq);
}

TEST(RunningRewardScale, TheFirstBatchIsScaledToDeviationOneAndLaterOnesBlendIn) {
  learner::RunningRewardScale scale;
  std::vector<double> first = {10.0, 20.0, 30.0, 40.0};
  scale.apply(first);
  EXPECT_NEAR(deviation(first), 1.0, 1e-9);
  EXPECT_NEAR(scale.standard_deviation(), std::sqrt(125.0), 1e-12);
  // 999 zeros and one outlier: batch mean 1000, variance 999e6, blended in at 1 %.
  std::vector<double> outlier(1000, 0.0);
  outlier.back() = 1e6;
  scale.apply(outlier);
  const double mean = 0.99 * 25.0 + 0.01 * 1000.0;
  const double expected =
      std::sqrt(0.99 * (125.0 + (25.0 - mean) * (25.0 - mean)) + 0.01 * (999e6 + (1000.0 - mean) * (1000.0 - mean)));
  EXPECT_NEAR(scale.standard_deviation(), expected, 1e-9 * expected);
  EXPECT_EQ(outlier.back(), learner::RunningRewardScale::kClip) << "1e6 / 3161 is clipped";
  EXPECT_EQ(outlier.front(), 0.0);
  learner::RunningRewardScale restored;
  restored.restore(scale.state());
  std::vector<double> a = {1.0, 2.0}, b = a;
  scale.apply(a);
  restored.apply(b);
  EXPECT_EQ(a, b);
}

}  // namespace
