// The step pipeline as a whole: determinism, snapshot and restore, conservation of vehicles, no overlaps.
#include <gtest/gtest.h>

#include <ostream>
#include <vector>

#include "kernel/state_hash.hpp"
#include "support/allocation_counter.hpp"
#include "sim_fixtures.hpp"

namespace kernel {
namespace {

using imin_test::model_of;

std::vector<std::uint64_t> hashes_of_run(const Model& model, int steps) {
  Simulator simulator(model);
  State state(model);
  std::vector<std::uint64_t> hashes;
  for (int k = 0; k < steps; ++k) {
    simulator.step(state, nullptr);
    hashes.push_back(digest_state(state).total);
  }
  return hashes;
}

TEST(Simulator, TwoRunsOfTheSameModelAreIdenticalAtEveryStep) {
  const Model model = model_of("intersection", DriverKind::cityflow, 300);
  EXPECT_EQ(hashes_of_run(model, 300), hashes_of_run(model, 300));
}

TEST(Simulator, TwoModelsBuiltFromTheSameInputsAreIdentical) {
  ModelOptions options;
  options.idm_spread = 0.1;
  options.idm_accel_noise_mps2 = 0.3;
  options.seed = 7;
  const Model first = model_of("ring", DriverKind::idm, 200, options);
  const Model second = model_of("ring", DriverKind::idm, 200, options);
  EXPECT_EQ(hashes_of_run(first, 200), hashes_of_run(second, 200));
  options.seed = 8;
  const Model other_seed = model_of("ring", DriverKind::idm, 200, options);
  EXPECT_NE(hashes_of_run(first, 200).back(), hashes_of_run(other_seed, 200).back()) << "the seed must matter";
}

// Snapshot at step k (a copy of the State), restore it into a State that has run elsewhere, continue: every
// later step must hash exactly as in the uninterrupted run.
void expect_snapshot_restore_is_exact(const std::string& scenario, DriverKind driver, int steps,
                                      CityflowVersion version = CityflowVersion::current) {
  ModelOptions options;
  options.cityflow_version = version;
  const Model model = model_of(scenario, driver, steps, options);
  const std::vector<std::uint64_t> reference = hashes_of_run(model, steps);
  for (const int k : {0, 1, 17, steps / 2, steps - 1}) {
    Simulator simulator(model);
    State state(model);
    for (int j = 0; j < k; ++j) simulator.step(state, nullptr);
    const State snapshot = state;
    for (int j = k; j < steps; ++j) simulator.step(state, nullptr);  // wander off
    state = snapshot;                                                 // restore
    for (int j = k; j < steps; ++j) {
      simulator.step(state, nullptr);
      ASSERT_EQ(digest_state(state).total, reference[static_cast<std::size_t>(j)])
          << scenario << ": snapshot at step " << k << ", restored, differs at step " << j + 1;
    }
  }
}

TEST(Simulator, SnapshotRestoreAndContinueEqualsTheUninterruptedRunOnTheRing) {
  expect_snapshot_restore_is_exact("ring", DriverKind::idm, 120);
}

TEST(Simulator, SnapshotRestoreAndContinueEqualsTheUninterruptedRunOnHangzhou) {
  expect_snapshot_restore_is_exact("hangzhou_4x4", DriverKind::cityflow, 240);
}

TEST(Simulator, SnapshotRestoreAndContinueEqualsTheUninterruptedRunWithTheCityflow2019Rules) {
  expect_snapshot_restore_is_exact("la_1x4", DriverKind::cityflow, 240, CityflowVersion::v2019);
}

TEST(Simulator, RestoringIntoAStateOfTheSameModelDoesNotAllocate) {
  const Model model = model_of("intersection", DriverKind::cityflow, 60);
  Simulator simulator(model);
  State state(model);
  for (int j = 0; j < 30; ++j) simulator.step(state, nullptr);
  State snapshot = state;
  for (int j = 0; j < 30; ++j) simulator.step(state, nullptr);
  const imin_test::AllocationCounter counter;
  state = snapshot;
  snapshot = state;
  EXPECT_EQ(counter.count(), 0u);
}

struct Case {
  const char* scenario;
  DriverKind driver;
  int steps;
};

void PrintTo(const Case& c, std::ostream* out) {
  *out << c.scenario << " / driver " << static_cast<int>(c.driver) << " / " << c.steps << " steps";
}

class EveryDriverOnEveryScenario : public ::testing::TestWithParam<Case> {};

TEST_P(EveryDriverOnEveryScenario, ConservesVehiclesAndNeverOverlaps) {
  const Case c = GetParam();
  const Model model = model_of(c.scenario, c.driver, c.steps);
  Simulator simulator(model);
  State state(model);
  double smallest = HUGE_VAL;
  for (int k = 0; k < c.steps; ++k) {
    simulator.step(state, nullptr);
    imin_test::expect_vehicles_conserved(state);
    smallest = std::min(smallest, imin_test::smallest_gap_m(model, state));
    ASSERT_GE(smallest, -1e-6) << c.scenario << ": vehicles overlap after step " << k + 1;
  }
  EXPECT_GT(state.counters().entered, 0u);
  std::printf("%s: %u entered, %u left, %llu guard interventions, smallest gap %.3f m\n", c.scenario,
              state.counters().entered, state.counters().finished,
              static_cast<unsigned long long>(state.counters().collision_interventions), smallest);
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  static const char* const kDrivers[] = {"cityflow", "krauss", "krauss1998", "idm", "replay"};
  std::string name = std::string(info.param.scenario) + "_" + kDrivers[static_cast<int>(info.param.driver)];
  for (char& ch : name) {
    if (ch == ':') ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(
    Kernel, EveryDriverOnEveryScenario,
    ::testing::Values(Case{"ring", DriverKind::cityflow, 300}, Case{"ring", DriverKind::krauss, 300},
                      Case{"ring", DriverKind::krauss1998, 300}, Case{"ring", DriverKind::idm, 300},
                      Case{"intersection", DriverKind::cityflow, 300}, Case{"intersection", DriverKind::krauss, 300},
                      Case{"intersection", DriverKind::krauss1998, 300}, Case{"intersection", DriverKind::idm, 300},
                      Case{"grid:2x3", DriverKind::cityflow, 300}, Case{"grid:2x3", DriverKind::idm, 300},
                      Case{"la_1x4", DriverKind::cityflow, 600}, Case{"la_1x4", DriverKind::krauss, 600},
                      Case{"la_1x4", DriverKind::krauss1998, 600}, Case{"la_1x4", DriverKind::idm, 600},
                      Case{"hangzhou_4x4", DriverKind::cityflow, 600}, Case{"hangzhou_4x4", DriverKind::krauss, 600},
                      Case{"hangzhou_4x4", DriverKind::krauss1998, 600},
                      Case{"hangzhou_4x4", DriverKind::idm, 600}),
    case_name);

}  // namespace
}  // namespace kernel
