// Gap filling: each position-based method on tracks with known answers (constant speed, constant acceleration,
// a stop), PCHIP's monotonicity, the Kalman smoother through its observations, and positions from interpolated
// points that arrive at the next sighting.
#include "learner/data/gap_filling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

learner::ExpertPoint at(std::uint32_t ordinal, double t_s, double route_m, double speed) {
  learner::ExpertPoint p;
  p.ordinal = ordinal;
  p.time_ms = std::llround(t_s * 1000.0);
  p.route_m = route_m;
  p.speed_mps = speed;
  p.next_speed_mps = speed;
  p.features[1] = static_cast<float>(speed / 20.0);
  return p;
}

// A vehicle accelerating at 0.5 m/s^2 from 2 m/s, sighted at 0, 10, 20 and 30 s, and its dense truth.
struct Accelerating {
  learner::ExpertTrajectories sparse, dense;
  Accelerating() {
    for (int t = 0; t <= 30; ++t) {
      const learner::ExpertPoint p = at(0, t, 2.0 * t + 0.25 * t * t, 2.0 + 0.5 * t);
      dense.points.push_back(p);
      if (t % 10 == 0) sparse.points.push_back(p);
    }
  }
};

TEST(GapFilling, EveryMethodIsExactAtConstantSpeed) {
  learner::ExpertTrajectories sparse, dense;
  for (int t = 0; t <= 20; ++t) {
    dense.points.push_back(at(3, t, 5.0 + 8.0 * t, 8.0));
    if (t % 5 == 0) sparse.points.push_back(dense.points.back());
  }
  const learner::ExpertGaps gaps = learner::expert_gaps(sparse, 20.0, 1000, false);
  ASSERT_EQ(gaps.queries.size(), 16u);
  for (const char* method : {"linear", "pchip", "kalman"}) {
    const auto filled = learner::fill_positions(method, sparse, gaps);
    ASSERT_TRUE(filled.ok());
    const learner::RecoveryError e = learner::recovery_error(gaps, filled.value(), dense);
    std::printf("%s at constant speed: position %.2e m, speed %.2e m/s\n", method, e.position_m, e.speed_mps);
    EXPECT_EQ(e.points, 16u);
    EXPECT_LT(e.position_m, 1e-9) << method;  // observations a constant velocity fits: every method is exact
    EXPECT_LT(e.speed_mps, 1e-9) << method;
  }
  EXPECT_EQ(learner::fill_positions("spline", sparse, gaps).error().message,
            "--method spline: expected linear, pchip, kalman or indnet");
}

TEST(GapFilling, UnderAccelerationPchipAndKalmanBeatLinear) {
  const Accelerating a;
  const learner::ExpertGaps gaps = learner::expert_gaps(a.sparse, 20.0, 1000, false);
  double linear = 0.0;
  for (const char* method : {"linear", "pchip", "kalman"}) {
    const learner::RecoveryError e =
        learner::recovery_error(gaps, learner::fill_positions(method, a.sparse, gaps).value(), a.dense);
    std::printf("%s: position %.3f m, speed %.3f m/s\n", method, e.position_m, e.speed_mps);
    if (std::string(method) == "linear") {
      linear = e.position_m;
      EXPECT_NEAR(e.position_m, 0.25 * std::sqrt(3333.0 / 9.0), 1e-9);  // RMS of 0.25 s (10 - s) over s = 1..9
    } else {
      EXPECT_LT(e.position_m, 0.5 * linear) << method;
    }
  }
}

TEST(GapFilling, PchipNeverGoesBackwardsThroughAStop) {
  learner::ExpertTrajectories sparse;
  sparse.points = {at(1, 0, 0, 10), at(1, 10, 100, 0), at(1, 40, 100, 0), at(1, 50, 150, 9)};
  const learner::ExpertGaps gaps = learner::expert_gaps(sparse, 20.0, 1000, false);
  const std::vector<learner::RecoveredPoint> r = learner::fill_positions("pchip", sparse, gaps).value();
  double last = 0.0;
  for (std::size_t q = 0; q < r.size(); ++q) {
    EXPECT_GE(r[q].route_m, last - 1e-9) << q;
    EXPECT_GE(r[q].speed_mps, -1e-9) << q;
    last = r[q].route_m;
  }
  // Standing still between 10 and 40 s: exactly at 100 m.
  EXPECT_DOUBLE_EQ(r[9 + 15].route_m, 100.0);
  // A crawl (1 m in 10 s) between two fast stretches: slopes from the mean of the neighbouring secants would
  // overshoot 101 m and come back; Fritsch-Carlson's harmonic mean keeps the crawl monotone.
  learner::ExpertTrajectories crawl;
  crawl.points = {at(2, 0, 0, 10), at(2, 10, 100, 1), at(2, 20, 101, 1), at(2, 30, 200, 10)};
  const learner::ExpertGaps crawl_gaps = learner::expert_gaps(crawl, 20.0, 1000, false);
  const std::vector<learner::RecoveredPoint> c = learner::fill_positions("pchip", crawl, crawl_gaps).value();
  for (std::size_t q = 9; q < 18; ++q) {
    EXPECT_GE(c[q].route_m, 100.0) << q;
    EXPECT_LE(c[q].route_m, 101.0) << q;
    EXPECT_GE(c[q].speed_mps, 0.0) << q;
  }
}

TEST(GapFilling, PositionsOfInterpolatedPointsArriveAtTheNextSighting) {
  const Accelerating a;
  const learner::ExpertGaps gaps = learner::expert_gaps(a.sparse, 20.0, 1000, false);
  // The true speeds as interpolated points: the trapezoid of a linear speed is exact.
  Eigen::MatrixXd points =
      Eigen::MatrixXd::Zero(learner::kDrivingPointSize, static_cast<Eigen::Index>(gaps.queries.size()));
  for (std::size_t q = 0; q < gaps.queries.size(); ++q) {
    const double t = static_cast<double>(gaps.queries.places[q].time_ms) / 1000.0;
    points(1, static_cast<Eigen::Index>(q)) = learner::normalise_entry(1, (2.0 + 0.5 * t) / 20.0);
  }
  const std::vector<learner::RecoveredPoint> r = learner::positions_of_points(a.sparse, gaps, points);
  const learner::RecoveryError e = learner::recovery_error(gaps, r, a.dense);
  EXPECT_LT(e.position_m, 1e-9);
  EXPECT_LT(e.speed_mps, 1e-6);
  // Zero speeds everywhere: the position is linear in time.
  const Eigen::MatrixXd stopped = Eigen::MatrixXd::Constant(points.rows(), points.cols(), -1.0);
  learner::ExpertTrajectories still = a.sparse;
  for (learner::ExpertPoint& p : still.points) p.speed_mps = 0.0;
  const std::vector<learner::RecoveredPoint> s = learner::positions_of_points(still, gaps, stopped);
  EXPECT_DOUBLE_EQ(s[4].route_m, 0.0 + (45.0 - 0.0) * 5.0 / 10.0);
  // The filled expert holds the observed and the filled points in time order, with the points' actions.
  const learner::ExpertTrajectories filled = learner::filled_expert(a.sparse, gaps, points, r, 20.0);
  ASSERT_EQ(filled.points.size(), 31u);
  for (std::size_t k = 0; k < filled.points.size(); ++k)
    EXPECT_EQ(filled.points[k].time_ms, static_cast<std::int64_t>(k) * 1000);
  EXPECT_DOUBLE_EQ(filled.points[5].next_speed_mps, 20.0 * learner::denormalise_entry(11, 0.0));
}

}  // namespace
