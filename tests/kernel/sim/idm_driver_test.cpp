// The IDM expert keeps itself collision-free: the main job's ring expert (10 % parameter spread, 0.3 m/s^2
// acceleration noise, 300 s) and the intersection need no intervention of the collision guard, and the ring still
// forms its stop-and-go wave (Sugiyama's experiment), so imitating it is not trivial.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_fixtures.hpp"

namespace kernel {
namespace {

struct SpeedStats final : ObservationSink {
  double sum = 0.0, sum_sq = 0.0, lowest = HUGE_VAL, highest = 0.0;
  std::size_t n = 0;
  std::int64_t from_ms = 0;
  void on_point(const DensePoint& p) override {
    if (p.time_ms < from_ms) return;
    sum += p.speed_mps;
    sum_sq += p.speed_mps * p.speed_mps;
    lowest = std::min(lowest, p.speed_mps);
    highest = std::max(highest, p.speed_mps);
    ++n;
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  double sd() const { return std::sqrt(sum_sq / static_cast<double>(n) - (sum / static_cast<double>(n)) * (sum / static_cast<double>(n))); }
};

TEST(IdmDriver, TheMainJobsRingExpertNeedsNoCollisionGuardAndStillMakesAWave) {
  ModelOptions options;
  options.seed = 1;
  options.idm_spread = 0.1;
  options.idm_accel_noise_mps2 = 0.3;
  const Model model = imin_test::model_of("ring", DriverKind::idm, 300, options);
  Simulator simulator(model);
  State state(model);
  SpeedStats stats;
  stats.from_ms = 200'000;
  for (int k = 0; k < 300; ++k) simulator.step(state, &stats);
  EXPECT_EQ(state.counters().collision_interventions, 0u);
  EXPECT_GE(imin_test::smallest_gap_m(model, state), 0.0);
  EXPECT_GT(stats.sd(), 1.0) << "the stop-and-go wave";
  EXPECT_LT(stats.lowest, 0.5 * stats.sum / static_cast<double>(stats.n));
}

TEST(IdmDriver, TheIntersectionNeedsNoCollisionGuard) {
  for (const double noise : {0.0, 0.3}) {
    ModelOptions options;
    options.idm_spread = 0.1;
    options.idm_accel_noise_mps2 = noise;
    const Model model = imin_test::model_of("intersection", DriverKind::idm, 600, options);
    Simulator simulator(model);
    State state(model);
    for (int k = 0; k < 600; ++k) simulator.step(state, nullptr);
    EXPECT_EQ(state.counters().collision_interventions, 0u) << "noise " << noise;
    EXPECT_GT(state.counters().finished, 50u);
  }
}

}  // namespace
}  // namespace kernel
