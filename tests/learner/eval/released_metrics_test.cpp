// The released metrics (learner/eval/released_metrics.hpp) on hand-made trajectories whose values are worked out by
// hand: the position mean runs over every second of the episode with zeros where no expert vehicle is; the
// position is lane order x road length + position in lane, in km or with LA's metres; a side missing at a second
// is read at (its last lane order + 1) x the present side's road, or 0 when never seen; a generated-only row counts
// in the sum but not in m; RMSE_time groups dense rows by (vehicle, lane) and pairs sparse timestamps in order.
#include "learner/eval/released_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using learner::TrajectorySample;
using learner::VehicleTrack;

// Drivable 0 is 300 m long, drivable 1 500 m.
const std::vector<double> kLanes = {300.0, 500.0};

// A row at second `s` on `drivable`, `position_m` into it.
TrajectorySample at(int s, std::uint32_t drivable, double position_m, double speed = 10.0) {
  return {s * 1000, 0.0, speed, drivable, position_m};
}

VehicleTrack track(std::uint32_t vehicle, std::vector<TrajectorySample> samples) {
  VehicleTrack t;
  t.vehicle = vehicle;
  t.samples = std::move(samples);
  return t;
}

learner::ReleasedMetricOptions episode(std::int64_t seconds, double road_length_per_m = 1e-3) {
  learner::ReleasedMetricOptions o;
  o.episode_s = seconds;
  o.units.road_length_per_m = road_length_per_m;
  return o;
}

TEST(ReleasedMetrics, ThePositionMeanRunsOverTheWholeEpisodeWithZerosWhereNoExpertVehicleIs) {
  // 100 m off on each of seconds 0-4; nothing at seconds 5-9.
  std::vector<TrajectorySample> e, g;
  for (int s = 0; s < 5; ++s) e.push_back(at(s, 0, 10.0 * s)), g.push_back(at(s, 0, 10.0 * s + 100.0));
  const std::vector<VehicleTrack> expert = {track(0, e)}, generated = {track(0, g)};
  EXPECT_NEAR(learner::released_metrics(expert, generated, kLanes, episode(5)).rmse_pos, 0.1, 1e-15);
  EXPECT_NEAR(learner::released_metrics(expert, generated, kLanes, episode(10)).rmse_pos, 0.05, 1e-15);
  EXPECT_EQ(learner::released_metrics(expert, expert, kLanes, episode(10)).rmse_pos, 0.0);
}

TEST(ReleasedMetrics, ThePositionIsLaneOrderTimesTheCurrentRoadPlusThePositionInLaneInTheFilesUnit) {
  // At second 2 the expert is 10 m into drivable 1 (lane order 1): 1 x 0.5 + 0.010 km; the generated vehicle is
  // still 290 m into drivable 0: 0.290 km.
  const std::vector<VehicleTrack> expert = {track(0, {at(0, 0, 100), at(1, 0, 200), at(2, 1, 10)})};
  const std::vector<VehicleTrack> generated = {track(0, {at(0, 0, 100), at(1, 0, 200), at(2, 0, 290)})};
  EXPECT_NEAR(learner::released_metrics(expert, generated, kLanes, episode(3)).rmse_pos, (0.51 - 0.29) / 3, 1e-15);
  // LA's roadnet_len.json is in metres: 1 x 500 + 0.010 against 0.290.
  EXPECT_NEAR(learner::released_metrics(expert, generated, kLanes, episode(3, 1.0)).rmse_pos, (500.01 - 0.29) / 3,
              1e-12);
}

TEST(ReleasedMetrics, AMissingSideIsReadAtItsNextLaneOrderTimesThePresentRoadOrAtZeroWhenNeverSeen) {
  // Second 2: the generated vehicle is gone after seconds 0-1 on lane order 0, so it is read at (0 + 1) x 0.5 km
  // against the expert's 0.51. Second 0: a generated-only vehicle 7 at 0.3 km, never seen in the expert, is read
  // against 0 and counts in the sum but not in m (m = 1, vehicle 0 matching exactly).
  const std::vector<VehicleTrack> expert = {track(0, {at(0, 0, 100), at(1, 0, 200), at(2, 1, 10)})};
  const std::vector<VehicleTrack> generated = {track(0, {at(0, 0, 100), at(1, 0, 200)}), track(7, {at(0, 0, 300)})};
  const learner::ReleasedMetrics m = learner::released_metrics(expert, generated, kLanes, episode(3));
  EXPECT_NEAR(m.rmse_pos, (0.3 + 0.0 + 0.01) / 3, 1e-15);
  // 10 m/s against 0 where a side is missing; second 0 sums vehicle 7's 10 m/s over m = 1.
  EXPECT_NEAR(m.rmse_speed_mps, (10.0 + 0.0 + 10.0) / 3, 1e-12);
  // A second with only generated rows has m = 0 and contributes 0.
  const std::vector<VehicleTrack> late = {track(0, {at(0, 0, 100), at(1, 0, 200), at(2, 1, 10)}),
                                          track(7, {at(3, 0, 300)})};
  EXPECT_NEAR(learner::released_metrics(expert, late, kLanes, episode(4)).rmse_pos, 0.0, 1e-15);
  // An expert vehicle seen before and missing now, against a generated one present: read at (order + 1) x road.
  const std::vector<VehicleTrack> short_expert = {track(0, {at(0, 0, 100), at(1, 0, 200)})};
  const std::vector<VehicleTrack> long_generated = {track(0, {at(0, 0, 100), at(1, 0, 200), at(2, 1, 20)}),
                                                    track(1, {at(2, 0, 50)})};
  const std::vector<VehicleTrack> second_expert = {short_expert[0], track(1, {at(2, 0, 50)})};
  // Second 2: vehicle 0 only generated, expert read at (0 + 1) x 0.5 = 0.5 against 0.52; m = 1 (vehicle 1 exact).
  EXPECT_NEAR(learner::released_metrics(second_expert, long_generated, kLanes, episode(3)).rmse_pos, 0.02 / 3, 1e-15);
}

TEST(ReleasedMetrics, ALapOfAOneLaneRingCountsAsALaneChangeSoThePositionIsTheDistanceTravelled) {
  // Round drivable 0 (300 m) from 250 m: 10 m into it again, 1 x 0.3 + 0.010 = 0.310 km, against a generated
  // vehicle 40 m behind, at 270 m on its first lap (0.270 km).
  const std::vector<VehicleTrack> expert = {track(0, {at(0, 0, 250), at(1, 0, 10)})};
  const std::vector<VehicleTrack> generated = {track(0, {at(0, 0, 250), at(1, 0, 270)})};
  EXPECT_NEAR(learner::released_metrics(expert, generated, kLanes, episode(2)).rmse_pos, 0.04 / 2, 1e-15);
}

TEST(ReleasedMetrics, OnlyRowsAtWholeSecondsEnterThePositionMean) {
  VehicleTrack e = track(0, {at(0, 0, 0)}), g = track(0, {at(0, 0, 0)});
  e.samples.push_back({1500, 0.0, 10.0, 0, 15.0});
  g.samples.push_back({1500, 0.0, 10.0, 0, 999.0});
  EXPECT_EQ(learner::released_metrics({e}, {g}, kLanes, episode(2)).rmse_pos, 0.0);
}

TEST(ReleasedMetrics, DenseTravelTimeComparesTheDurationsOfEachVehicleAndLaneGroup) {
  // Vehicle 0: lane 0 lasts 4 s and lane 1 4 s in the expert, 6 s and 2 s generated. Vehicle 1: lane 0 for 3 s,
  // missing in the generated set (duration 0).
  std::vector<TrajectorySample> e0, g0, e1;
  for (int s = 0; s <= 4; ++s) e0.push_back(at(s, 0, s));
  for (int s = 5; s <= 9; ++s) e0.push_back(at(s, 1, s));
  for (int s = 0; s <= 6; ++s) g0.push_back(at(s, 0, s));
  for (int s = 7; s <= 9; ++s) g0.push_back(at(s, 1, s));
  for (int s = 0; s <= 3; ++s) e1.push_back(at(s, 0, s));
  const learner::ReleasedMetrics m =
      learner::released_metrics({track(0, e0), track(1, e1)}, {track(0, g0)}, kLanes, episode(10));
  EXPECT_EQ(m.lane_groups, 3u);
  EXPECT_NEAR(m.rmse_time_dense_s, std::sqrt((4.0 + 4.0 + 9.0) / 3.0), 1e-15);
}

TEST(ReleasedMetrics, SparseRowsAreTheFirstTheLastAndEachRowBeforeAGap) {
  const VehicleTrack t = track(3, {at(0, 0, 0), at(1, 0, 1), at(2, 0, 2), at(5, 1, 0), at(6, 1, 1), at(7, 1, 2)});
  const std::vector<VehicleTrack> sparse = learner::released_sparse({t}, 1000);
  ASSERT_EQ(sparse.size(), 1u);
  ASSERT_EQ(sparse[0].samples.size(), 3u);
  EXPECT_EQ(sparse[0].vehicle, 3u);
  EXPECT_EQ(sparse[0].samples[0].time_ms, 0);
  EXPECT_EQ(sparse[0].samples[1].time_ms, 2000);  // before the gap; the row after it (5 s) is not kept
  EXPECT_EQ(sparse[0].samples[2].time_ms, 7000);
}

TEST(ReleasedMetrics, SparseTravelTimePairsTheSortedTimestampsInOrderAndAveragesOverVehicles) {
  // Vehicle 0's sparse rows: expert [0, 2, 7] (first, before the gap to 5, last), generated [0, 3, 10] (the lane
  // change at 10 is no gap): pairs (0,0), (2,3), (7,10). Vehicle 1, missing: its expert [4, 6] against [4].
  const VehicleTrack e0 = track(0, {at(0, 0, 0), at(1, 0, 1), at(2, 0, 2), at(5, 1, 0), at(6, 1, 1), at(7, 1, 2)});
  const VehicleTrack g0 = track(0, {at(0, 0, 0), at(1, 0, 1), at(2, 0, 2), at(3, 0, 3), at(6, 1, 0), at(7, 1, 1),
                                    at(8, 1, 2), at(9, 1, 3), at(10, 0, 0)});
  const VehicleTrack e1 = track(1, {at(4, 0, 0), at(5, 0, 1), at(6, 0, 2)});
  const learner::ReleasedMetrics m = learner::released_metrics({e0, e1}, {g0}, kLanes, episode(11));
  const double v0 = std::sqrt((0.0 + 1.0 + 9.0) / 3.0);
  const double v1 = std::sqrt((0.0 + 4.0) / 2.0);
  EXPECT_NEAR(m.rmse_time_sparse_s, (v0 + v1) / 2.0, 1e-15);
}

}  // namespace
