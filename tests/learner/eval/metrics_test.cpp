// The evaluation metrics on hand-made trajectory pairs whose RMSEs are known: identical sets give 0; a constant
// offset gives the offset; the per-second mean covers only the expert vehicles present at that second; a vehicle
// the generated set lacks counts with speed 0 at position 0 (before entering) or where it was last seen (after
// leaving); travel times compare trip by trip, with an unfinished generated trip counted to the run's end.
#include "learner/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

learner::VehicleTrack track(std::uint32_t vehicle, int from_s, int to_s, double offset_m, double speed) {
  learner::VehicleTrack t;
  t.vehicle = vehicle;
  for (int s = from_s; s <= to_s; ++s) t.samples.push_back({s * 1000, offset_m + speed * (s - from_s), speed});
  return t;
}

TEST(Metrics, IdenticalSetsHaveNoError) {
  std::vector<learner::VehicleTrack> a = {track(0, 0, 9, 0, 10), track(1, 2, 7, 0, 5)};
  a[0].completed = true;
  a[0].travel_time_s = 9;
  const learner::TrajectoryMetrics m = learner::compare_trajectories(a, a, 10000);
  EXPECT_EQ(m.rmse_pos_km, 0.0);
  EXPECT_EQ(m.rmse_speed_mps, 0.0);
  EXPECT_EQ(m.rmse_time_s, 0.0);
  EXPECT_EQ(m.seconds, 10u);
  EXPECT_EQ(m.expert_vehicles, 2u);
  EXPECT_EQ(m.missing_vehicles, 0u);
}

TEST(Metrics, ThePerSecondMeanCoversTheExpertVehiclesPresent) {
  // Vehicle 0 is 10 m off for 5 s; vehicle 1 is 20 m off and 2 m/s slower during seconds 0 and 1 only.
  const std::vector<learner::VehicleTrack> expert = {track(0, 0, 4, 0, 10), track(1, 0, 1, 0, 10)};
  const std::vector<learner::VehicleTrack> generated = {track(0, 0, 4, 10, 10), track(1, 0, 1, 20, 8)};
  const learner::TrajectoryMetrics m = learner::compare_trajectories(expert, generated, 5000);
  // Second 1: vehicle 1 is 20 - 2 = 18 m off (it drove 8 m instead of 10).
  const double pos_m = (std::sqrt((100.0 + 400.0) / 2) + std::sqrt((100.0 + 324.0) / 2) + 3 * 10.0) / 5;
  EXPECT_NEAR(m.rmse_pos_km, pos_m / 1000.0, 1e-15);
  EXPECT_NEAR(m.rmse_speed_mps, (2 * std::sqrt(4.0 / 2)) / 5, 1e-15);
  EXPECT_EQ(m.seconds, 5u);
}

TEST(Metrics, AMissingOrEarlyLeavingVehicleCountsAsThePapersEvaluationCountsIt) {
  const std::vector<learner::VehicleTrack> expert = {track(0, 0, 3, 0, 10), track(1, 0, 3, 0, 10)};
  // Vehicle 0 is absent; vehicle 1 leaves after second 1 at 10 m.
  const std::vector<learner::VehicleTrack> generated = {track(1, 0, 1, 0, 10)};
  const learner::TrajectoryMetrics m = learner::compare_trajectories(expert, generated, 4000);
  EXPECT_EQ(m.missing_vehicles, 1u);
  // Per second: vehicle 0 off by its whole route (0, 10, 20, 30 m); vehicle 1 off by 0, 0, 10, 20 m.
  double pos = 0.0, speed = 0.0;
  const double off0[4] = {0, 10, 20, 30}, off1[4] = {0, 0, 10, 20}, dv1[4] = {0, 0, 10, 10};
  for (int s = 0; s < 4; ++s) {
    pos += std::sqrt((off0[s] * off0[s] + off1[s] * off1[s]) / 2);
    speed += std::sqrt((100.0 + dv1[s] * dv1[s]) / 2);
  }
  EXPECT_NEAR(m.rmse_pos_km, pos / 4 / 1000.0, 1e-15);
  EXPECT_NEAR(m.rmse_speed_mps, speed / 4, 1e-13);
}

TEST(Metrics, TravelTimesCompareTripByTripAndAnUnfinishedTripCountsToTheEnd) {
  std::vector<learner::VehicleTrack> expert = {track(0, 0, 10, 0, 10), track(1, 0, 20, 0, 10), track(2, 5, 8, 0, 1)};
  expert[0].completed = true;
  expert[0].travel_time_s = 10;
  expert[1].completed = true;
  expert[1].travel_time_s = 20;  // vehicle 2 never finishes in the expert: not timed
  std::vector<learner::VehicleTrack> generated = {track(0, 0, 12, 0, 10), track(1, 3, 30, 0, 10), track(2, 5, 8, 0, 1)};
  generated[0].completed = true;
  generated[0].travel_time_s = 12;  // 2 s late; vehicle 1 enters at 3 s and is still driving at the end, 40 s
  const learner::TrajectoryMetrics m = learner::compare_trajectories(expert, generated, 40000);
  EXPECT_EQ(m.timed_vehicles, 2u);
  EXPECT_NEAR(m.rmse_time_s, std::sqrt((4.0 + 17.0 * 17.0) / 2), 1e-12);
}

TEST(Metrics, TheRingsTravelTimeIsTheFirstLap) {
  learner::VehicleTrack t = track(0, 3, 40, 57.5, 10.0);
  learner::set_first_lap_time(t, 230.0);
  EXPECT_TRUE(t.completed);
  EXPECT_EQ(t.travel_time_s, 23.0);  // 230 m at 10 m/s
  learner::VehicleTrack slow = track(1, 0, 10, 0, 1.0);
  learner::set_first_lap_time(slow, 230.0);
  EXPECT_FALSE(slow.completed);
}

}  // namespace
