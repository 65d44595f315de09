// The run phase never allocates: every driver model steps ring, intersection and hangzhou_4x4 for 3,000 steps
// under the allocation guard (malloc/new counted, Eigen's run-time malloc check armed), after the build phase.
// And the State's memory per vehicle stays within a recorded budget.
#include <gtest/gtest.h>

#include "sim_fixtures.hpp"
#include "support/allocation_counter.hpp"

namespace kernel {
namespace {

using imin_test::model_of;

constexpr int kSteps = 3000;

// Counts what the sink would keep, without allocating.
class CountingSink final : public ObservationSink {
 public:
  void on_point(const DensePoint& point) override { points_ += point.sighted ? 2 : 1; }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override { ++exits_; }
  std::uint64_t points_ = 0;
  std::uint64_t exits_ = 0;
};

void expect_no_allocation_while_stepping(const char* scenario, DriverKind driver,
                                         CityflowVersion version = CityflowVersion::current) {
  ModelOptions options;
  options.cameras.kind = CameraOptions::Kind::signals;
  options.cityflow_version = version;
  const Model model = model_of(scenario, driver, kSteps, options);
  Simulator simulator(model);
  State state(model);
  CountingSink sink;
  {
    static const char* const kWhat[] = {"stepping cityflow", "stepping krauss", "stepping krauss1998",
                                        "stepping idm", "stepping replay"};
    const imin_test::AllocationGuard guard(kWhat[static_cast<int>(driver)]);
    for (int k = 0; k < kSteps; ++k) simulator.step(state, &sink);
  }
  EXPECT_GT(sink.points_, 0u) << scenario << ": the run must actually move vehicles";
}

TEST(RunPhase, EveryDriverStepsTheRingWithoutAllocating) {
  for (const DriverKind driver : {DriverKind::cityflow, DriverKind::krauss, DriverKind::krauss1998, DriverKind::idm}) {
    expect_no_allocation_while_stepping("ring", driver);
  }
}

TEST(RunPhase, EveryDriverStepsTheIntersectionWithoutAllocating) {
  for (const DriverKind driver : {DriverKind::cityflow, DriverKind::krauss, DriverKind::krauss1998, DriverKind::idm}) {
    expect_no_allocation_while_stepping("intersection", driver);
  }
}

TEST(RunPhase, EveryDriverStepsHangzhouWithoutAllocating) {
  for (const DriverKind driver : {DriverKind::cityflow, DriverKind::krauss, DriverKind::krauss1998, DriverKind::idm}) {
    expect_no_allocation_while_stepping("hangzhou_4x4", driver);
  }
}

TEST(RunPhase, TheCityflow2019RulesStepWithoutAllocating) {
  expect_no_allocation_while_stepping("la_1x4", DriverKind::cityflow, CityflowVersion::v2019);
  expect_no_allocation_while_stepping("hangzhou_4x4", DriverKind::cityflow, CityflowVersion::v2019);
}

TEST(RunPhase, TheReplayDriverStepsWithoutAllocating) {
  // A recorded IDM run of the ring, then the same ring driven by the replay driver.
  const Model recorded_model = model_of("ring", DriverKind::idm, kSteps);
  ModelOptions options;
  options.replay_first.assign(recorded_model.spawns.size() + 1, 0);
  for (std::size_t i = 0; i <= recorded_model.spawns.size(); ++i) {
    options.replay_first[i] = static_cast<std::uint32_t>(i * kSteps);
  }
  options.replay_speeds.assign(recorded_model.spawns.size() * kSteps, 1.0);
  const Model model = model_of("ring", DriverKind::replay, kSteps, options);
  Simulator simulator(model);
  State state(model);
  {
    const imin_test::AllocationGuard guard("replaying");
    for (int k = 0; k < kSteps; ++k) simulator.step(state, nullptr);
  }
  EXPECT_GT(state.route_m()[0], 1000.0) << "replayed speeds of 1 m/s must move the vehicles";
}

// Bytes of State per vehicle slot on Hangzhou: the recorded budget. It covers the running arrays (per network
// slot), the per-spawn records and the per-drivable lists, divided by the spawned vehicles. Raising it needs a
// reason in the commit.
TEST(StateMemory, StaysWithinTheRecordedBytesPerVehicle) {
  constexpr double kBudgetBytesPerVehicle = 160.0;
  const Model model = model_of("hangzhou_4x4", DriverKind::cityflow, 3600);
  const State state(model);
  const double per_vehicle = static_cast<double>(state.arena_bytes()) / static_cast<double>(model.spawns.size());
  std::printf("State arena: %zu bytes for %zu vehicles (%u network slots): %.1f bytes per vehicle\n",
              state.arena_bytes(), model.spawns.size(), model.max_running, per_vehicle);
  EXPECT_LE(per_vehicle, kBudgetBytesPerVehicle);
  EXPECT_GT(per_vehicle, 0.5 * kBudgetBytesPerVehicle) << "the budget is stale: record the new, smaller figure";
}

}  // namespace
}  // namespace kernel
