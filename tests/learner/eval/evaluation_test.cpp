// Evaluation: a policy measured against its own trajectories has no error; against a slower policy, the error is
// there and grows with the difference; on the ring the travel time is the first lap; a vehicle that leaves
// before the data's end counts as having completed its trip; recorded tracks hold what a dense.csv holds.
#include "learner/eval/evaluation.hpp"

#include <gtest/gtest.h>

#include "kernel/sim/sim_fixtures.hpp"
#include "learner/nets/float_mlp.hpp"

namespace {

learner::FloatMlp policy_with_bias(float bias) {
  learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 9, 1);
  policy.biases[2] = {bias, 0.5f};
  return policy;
}

TEST(Evaluation, APolicyAgainstItsOwnTrajectoriesHasNoError) {
  const kernel::Model model = imin_test::model_of("intersection", kernel::DriverKind::policy, 200);
  const learner::FloatMlp policy = policy_with_bias(1.0f);
  std::int64_t end = 0;
  const std::vector<learner::VehicleTrack> own =
      learner::policy_tracks(model, learner::float_model(policy, 20.0f), &end);
  EXPECT_EQ(end, 200000);
  const learner::TrajectoryMetrics m = learner::evaluate_policy(model, learner::float_model(policy, 20.0f), own);
  EXPECT_EQ(m.rmse_pos_km, 0.0);
  EXPECT_EQ(m.rmse_speed_mps, 0.0);
  EXPECT_EQ(m.rmse_time_s, 0.0);
  EXPECT_GT(m.timed_vehicles, 5u) << "vehicles leave within 200 s";
  EXPECT_EQ(m.missing_vehicles, 0u);
}

TEST(Evaluation, TheErrorGrowsWithTheDifferenceBetweenPolicies) {
  const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, 120);
  const learner::FloatMlp reference = policy_with_bias(1.0f);
  const std::vector<learner::VehicleTrack> expert =
      learner::policy_tracks(model, learner::float_model(reference, 20.0f), nullptr);
  const learner::FloatMlp near = policy_with_bias(0.8f), far = policy_with_bias(0.0f);
  const learner::TrajectoryMetrics a =
      learner::evaluate_policy(model, learner::float_model(near, 20.0f), expert, 230.0);
  const learner::TrajectoryMetrics b = learner::evaluate_policy(model, learner::float_model(far, 20.0f), expert, 230.0);
  EXPECT_GT(a.rmse_pos_km, 0.0);
  EXPECT_GT(b.rmse_pos_km, a.rmse_pos_km);
  EXPECT_GT(b.rmse_time_s, a.rmse_time_s);
  EXPECT_EQ(a.timed_vehicles, 22u) << "every ring vehicle laps within 120 s";
}

TEST(Evaluation, AnExpertVehicleThatLeavesBeforeTheDataEndsHasCompletedItsTrip) {
  learner::ExpertTrajectories e;
  for (int t = 0; t < 5; ++t) e.points.push_back({0, t * 1000, 0, 10.0 * t, 10, 10, {}});
  for (int t = 2; t < 10; ++t) e.points.push_back({1, t * 1000, 0, 10.0 * t, 10, 10, {}});
  const std::vector<learner::VehicleTrack> tracks = learner::expert_tracks(e);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_TRUE(tracks[0].completed);
  EXPECT_EQ(tracks[0].travel_time_s, 4.0);
  EXPECT_FALSE(tracks[1].completed) << "still driving when the data ends";
}

TEST(Evaluation, RecordedTracksHoldTheLanePointsADenseCsvHoldsAndTimeTripsByThem) {
  const kernel::Model model = imin_test::model_of("intersection", kernel::DriverKind::cityflow, 200);
  std::int64_t end = 0;
  const std::vector<learner::VehicleTrack> all = learner::driver_tracks(model, &end);
  const std::vector<learner::VehicleTrack> lanes = learner::recorded_tracks(model, nullptr, {}, &end);
  learner::RecordingRule later;
  later.from_first_step = true;
  const std::vector<learner::VehicleTrack> first_step = learner::recorded_tracks(model, nullptr, later, &end);
  ASSERT_EQ(all.size(), lanes.size());
  ASSERT_EQ(lanes.size(), first_step.size());
  std::size_t all_points = 0, lane_points = 0, completed = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    all_points += all[k].samples.size();
    lane_points += lanes[k].samples.size();
    ASSERT_EQ(first_step[k].samples.size() + 1, lanes[k].samples.size()) << "the entry point is left out";
    EXPECT_EQ(first_step[k].samples.front().time_ms, lanes[k].samples.front().time_ms + model.interval_ms);
    if (!lanes[k].completed) continue;
    ++completed;
    EXPECT_EQ(lanes[k].travel_time_s,
              static_cast<double>(lanes[k].samples.back().time_ms - lanes[k].samples.front().time_ms) / 1000.0);
    EXPECT_LT(lanes[k].samples.back().time_ms, 199000);
  }
  EXPECT_LT(lane_points, all_points) << "vehicles cross the intersection on lane links";
  EXPECT_GT(completed, 5u);
}

}  // namespace
