// The downsampler: which examples a trajectory's sightings give, with which inputs and answers.
#include "learner/data/interpolation_set.hpp"

#include <gtest/gtest.h>

namespace {

constexpr int K = learner::kDrivingPointSize;

// One trajectory of `n` points one second apart, feature 1 (speed / 20) = 0.05 k at point k, sighted where `seen`.
learner::RolloutBatch batch_of(std::size_t n, const std::vector<std::size_t>& seen) {
  learner::RolloutBatch b;
  b.observations = Eigen::MatrixXd::Zero(kernel::kFeatureCount, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    b.observations(1, static_cast<Eigen::Index>(k)) = 0.05 * static_cast<double>(k);
    b.actions.push_back(0.5);
    b.time_ms.push_back(static_cast<std::int64_t>(k) * 1000);
    b.sighted.push_back(0);
  }
  for (std::size_t k : seen) b.sighted[k] = 1;
  b.trajectories.push_back({0, 7, 0, n, kernel::TrajectoryEnd::time_limit});
  return b;
}

learner::InterpolationSet downsample_of(const learner::RolloutBatch& b, bool gap_input) {
  return learner::downsample(b, learner::generated_driving_points(b), gap_input);
}

TEST(Downsampler, EveryPointBetweenTwoSightingsIsAnExampleWithItsDensePointAsTheAnswer) {
  const learner::RolloutBatch b = batch_of(8, {0, 3, 5});
  const learner::InterpolationSet set = downsample_of(b, false);
  // Points 1 and 2 lie between sightings 0 and 3, point 4 between 3 and 5; 6 and 7 follow the last sighting.
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set.inputs.rows(), learner::interpolator_input_size(false));
  const std::int64_t times[] = {1000, 2000, 4000};
  const std::size_t starts[] = {0, 0, 3}, ends[] = {3, 3, 5};
  for (std::size_t e = 0; e < 3; ++e) {
    EXPECT_EQ(set.places[e].ordinal, 7u);
    EXPECT_EQ(set.places[e].time_ms, times[e]);
    EXPECT_EQ(set.places[e].start, starts[e]);
    EXPECT_EQ(set.places[e].end, ends[e]);
    const auto c = static_cast<Eigen::Index>(e);
    // The anchors' speeds and the answer's, normalised: 2 (0.05 k) / 1.5 - 1.
    EXPECT_DOUBLE_EQ(set.inputs(1, c), 2.0 * 0.05 * static_cast<double>(starts[e]) / 1.5 - 1.0);
    EXPECT_DOUBLE_EQ(set.inputs(K + 1, c), 2.0 * 0.05 * static_cast<double>(ends[e]) / 1.5 - 1.0);
    EXPECT_DOUBLE_EQ(set.targets(1, c), 2.0 * 0.05 * static_cast<double>(times[e] / 1000) / 1.5 - 1.0);
    EXPECT_DOUBLE_EQ(set.targets(K - 1, c), 0.0);  // the action 0.5
    EXPECT_DOUBLE_EQ(set.inputs(2 * K, c),
                     static_cast<double>(times[e] - static_cast<std::int64_t>(starts[e]) * 1000) / 1e5);
  }
  // With the gap as an input: one more row, (t_e - t_s) / 100 s.
  const learner::InterpolationSet with_gap = downsample_of(b, true);
  ASSERT_EQ(with_gap.inputs.rows(), 2 * K + 2);
  EXPECT_DOUBLE_EQ(with_gap.inputs(2 * K + 1, 2), 0.02);
}

TEST(Downsampler, SightingsOnConsecutiveStepsOrASingleSightingGiveNoExamples) {
  EXPECT_EQ(downsample_of(batch_of(5, {0, 1, 2, 3, 4}), false).size(), 0u);
  EXPECT_EQ(downsample_of(batch_of(5, {2}), false).size(), 0u);
  EXPECT_EQ(downsample_of(batch_of(5, {}), false).size(), 0u);
}

}  // namespace
