// Krauss calibration: the sighting loss is 0 for the expert's own run and grows with a parameter's distance; random
// and tabu search on a small budget beat the scenario's default parameters on the sparse objective against an
// expert with hidden Krauss parameters, and are deterministic.
#include "learner/calibration.hpp"

#include <gtest/gtest.h>

#include <array>
#include <set>

#include "kernel/sim/sim_fixtures.hpp"
#include "learner/evaluation.hpp"

namespace {

constexpr int kSeconds = 240;

const kernel::Model& krauss_model() {
  static const kernel::Model model = [] {
    kernel::ModelOptions options;
    options.krauss_sigma = 0.0;  // deterministic, so the expert is reachable exactly
    options.cameras = kernel::parse_camera_options("signals").value();  // a zone 30-75 m before every stop line
    return imin_test::model_of("intersection", kernel::DriverKind::krauss, kSeconds, options);
  }();
  return model;
}

const learner::KraussParameters kHidden = {7.0, 1.0, 2.0};  // slow and gentle, below every lane limit

// The hidden expert's camera sightings as tracks.
struct SightingSink final : kernel::ObservationSink {
  std::map<std::uint32_t, learner::VehicleTrack> tracks;
  void on_point(const kernel::DensePoint& p) override {
    if (!p.sighted) return;
    learner::VehicleTrack& t = tracks[p.ordinal];
    t.vehicle = p.ordinal;
    t.samples.push_back({p.time_ms, p.route_m, p.speed_mps});
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
};

const std::vector<learner::VehicleTrack>& sightings() {
  static const std::vector<learner::VehicleTrack> all = [] {
    const kernel::Model expert = learner::with_krauss_parameters(krauss_model(), kHidden);
    kernel::Simulator simulator(expert);
    kernel::State state(expert);
    SightingSink sink;
    for (int k = 0; k < kSeconds; ++k) simulator.step(state, &sink);
    std::vector<learner::VehicleTrack> out;
    for (auto& [ordinal, track] : sink.tracks) out.push_back(track);
    return out;
  }();
  return all;
}

double loss_with(const learner::KraussParameters& p) {
  std::int64_t end = 0;
  const std::vector<learner::VehicleTrack> simulated =
      learner::driver_tracks(learner::with_krauss_parameters(krauss_model(), p), &end);
  return learner::sighting_loss(sightings(), simulated, end);
}

double default_loss() {
  std::int64_t end = 0;
  return learner::sighting_loss(sightings(), learner::driver_tracks(krauss_model(), &end), end);
}

TEST(Calibration, TheLossIsZeroAtTheHiddenParametersAndGrowsAwayFromThem) {
  ASSERT_GT(sightings().size(), 20u);
  EXPECT_EQ(loss_with(kHidden), 0.0);
  const double near = loss_with({kHidden.max_speed_mps * 1.1, kHidden.max_accel_mps2, kHidden.max_decel_mps2});
  const double far = loss_with({kHidden.max_speed_mps * 1.5, kHidden.max_accel_mps2, kHidden.max_decel_mps2});
  EXPECT_GT(near, 0.0);
  EXPECT_GT(far, near);
}

TEST(Calibration, RandomAndTabuSearchBeatTheDefaultParametersDeterministically) {
  const double baseline = default_loss();
  kernel::random::RandomStream random(1, 7);
  const learner::CalibrationResult rs = learner::calibrate_random_search(krauss_model(), sightings(), 20, random);
  EXPECT_EQ(rs.evaluated.size(), 20u);
  EXPECT_LT(rs.best.loss, baseline);
  kernel::random::RandomStream again(1, 7);
  EXPECT_EQ(learner::calibrate_random_search(krauss_model(), sightings(), 20, again).best.loss, rs.best.loss);
  const learner::CalibrationResult ts = learner::calibrate_tabu_search(krauss_model(), sightings(), 5);
  EXPECT_LT(ts.best.loss, baseline);
  // The walk evaluates each grid point once: the space shrinks as the paper's code removes evaluated points.
  std::set<std::array<double, 3>> seen;
  for (const learner::CalibrationStep& step : ts.evaluated) {
    const std::array<double, 3> p = {step.parameters.max_speed_mps, step.parameters.max_accel_mps2,
                                     step.parameters.max_decel_mps2};
    EXPECT_TRUE(seen.insert(p).second) << "evaluated twice: " << p[0] << ", " << p[1] << ", " << p[2];
  }
  EXPECT_EQ(ts.evaluated.size(), 1u + 10u * 5u) << "the start, then 10 neighbours per move";
  std::printf("default loss %.3f; random search %.3f at (%.2f m/s, %.2f, %.2f m/s2); tabu %.3f at (%.2f, %.2f, %.2f)"
              " after %zu evaluations; hidden (%.2f, %.2f, %.2f)\n",
              baseline, rs.best.loss, rs.best.parameters.max_speed_mps, rs.best.parameters.max_accel_mps2,
              rs.best.parameters.max_decel_mps2, ts.best.loss, ts.best.parameters.max_speed_mps,
              ts.best.parameters.max_accel_mps2, ts.best.parameters.max_decel_mps2, ts.evaluated.size(),
              kHidden.max_speed_mps, kHidden.max_accel_mps2, kHidden.max_decel_mps2);
}

}  // namespace
