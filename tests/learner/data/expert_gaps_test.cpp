// The expert's gaps: every step inside a gap between two sightings of a vehicle is a query, vehicles without gaps
// are counted (and contribute nothing), and a dense truth answers the queries it has a point for.
#include <gtest/gtest.h>

#include "learner/data/gap_filling.hpp"

namespace {

constexpr int K = learner::kDrivingPointSize;

learner::ExpertPoint point(std::uint32_t ordinal, std::int64_t t_ms, double speed) {
  learner::ExpertPoint p;
  p.ordinal = ordinal;
  p.time_ms = t_ms;
  p.speed_mps = speed;
  p.next_speed_mps = speed;
  p.route_m = speed * static_cast<double>(t_ms) / 1000.0;
  p.features[1] = static_cast<float>(speed / 20.0);
  return p;
}

TEST(ExpertGaps, EveryStepInsideAGapIsAQueryAndVehiclesWithoutGapsAreCounted) {
  learner::ExpertTrajectories sparse;
  sparse.points = {point(0, 0, 10), point(0, 4000, 10),    // three queries: 1, 2, 3 s
                   point(1, 2000, 5),                      // a single point
                   point(2, 5000, 6), point(2, 6000, 6)};  // consecutive steps only
  const learner::ExpertGaps gaps = learner::expert_gaps(sparse, 20.0, 1000, false);
  EXPECT_EQ(gaps.vehicles, 3u);
  EXPECT_EQ(gaps.vehicles_without_gaps, 2u);
  ASSERT_EQ(gaps.queries.size(), 3u);
  EXPECT_EQ(gaps.queries.targets.cols(), 0);
  for (std::size_t q = 0; q < 3; ++q) {
    EXPECT_EQ(gaps.queries.places[q].time_ms, static_cast<std::int64_t>(q + 1) * 1000);
    EXPECT_EQ(gaps.queries.places[q].start, 0u);
    EXPECT_EQ(gaps.queries.places[q].end, 1u);
  }
  // The answers from a dense set: a query whose time the dense set lacks is dropped.
  learner::ExpertTrajectories dense;
  dense.points = {point(0, 0, 10), point(0, 1000, 12), point(0, 3000, 8), point(0, 4000, 10)};
  const learner::InterpolationSet answered = learner::with_answers(gaps.queries, dense, 20.0);
  ASSERT_EQ(answered.size(), 2u);
  EXPECT_EQ(answered.places[1].time_ms, 3000);
  EXPECT_NEAR(answered.targets(1, 0), 2.0 * (12.0 / 20.0) / 1.5 - 1.0, 1e-7);  // features are float
  EXPECT_DOUBLE_EQ(answered.targets(K - 1, 1), 2.0 * (8.0 / 20.0) - 1.0);
}

TEST(ExpertGaps, AnEmptyExpertGivesNothingToInterpolate) {
  const learner::ExpertGaps gaps = learner::expert_gaps({}, 20.0, 1000, true);
  EXPECT_EQ(gaps.vehicles, 0u);
  EXPECT_EQ(gaps.queries.size(), 0u);
  EXPECT_EQ(gaps.queries.inputs.rows(), 2 * K + 2);
}

}  // namespace
