// The IDM expert is collision-free by construction (kernel/src/drivers/idm_driver.cpp): the main job's ring expert
// (10 % parameter spread, 0.3 m/s^2 acceleration noise, 300 s), rings of other densities and the intersection need
// no intervention of the collision guard on any of 100 seeds, and the ring still forms its stop-and-go wave
// (Sugiyama's experiment) on every one, so imitating it is not trivial.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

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
  double sd() const {
    return std::sqrt(sum_sq / static_cast<double>(n) - (sum / static_cast<double>(n)) * (sum / static_cast<double>(n)));
  }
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

// The speed spread after 200 s and the guard's interventions of one noisy IDM run.
struct NoisyRun {
  std::uint64_t interventions = 0;
  double late_speed_sd = 0.0;
};

NoisyRun noisy_idm_run(const std::string& scenario, std::uint64_t seed, int seconds) {
  ModelOptions options;
  options.seed = seed;
  options.idm_spread = 0.1;
  options.idm_accel_noise_mps2 = 0.3;
  const Model model = imin_test::model_of(scenario, DriverKind::idm, seconds, options);
  Simulator simulator(model);
  State state(model);
  SpeedStats stats;
  stats.from_ms = 200'000;
  for (int k = 0; k < seconds; ++k) simulator.step(state, &stats);
  return {state.counters().collision_interventions, stats.sd()};
}

TEST(IdmDriver, NoSeedAndNoDensityNeedsTheCollisionGuard) {
  // Before the trapezoid stopping distance, seeds 3, 4, 10, 13, 18, 19 and 42 of the ring needed 20 to 98.
  for (const char* scenario : {"ring", "ring:12", "ring:30", "ring:36", "intersection"}) {
    const bool intersection = std::string(scenario) == "intersection";
    std::uint64_t total = 0;
    double smallest_sd = HUGE_VAL;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      const NoisyRun run = noisy_idm_run(scenario, seed, intersection ? 600 : 300);
      EXPECT_EQ(run.interventions, 0u) << scenario << ", seed " << seed;
      total += run.interventions;
      smallest_sd = std::min(smallest_sd, run.late_speed_sd);
    }
    std::printf("%s: %llu interventions over 100 seeds; smallest speed sd after 200 s %.3f m/s\n", scenario,
                static_cast<unsigned long long>(total), smallest_sd);
    if (std::string(scenario) == "ring") {
      EXPECT_GT(smallest_sd, 1.0) << "the stop-and-go wave, on every seed";
    }
  }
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
