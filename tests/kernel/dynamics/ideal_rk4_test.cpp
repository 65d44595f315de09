// The ideal dynamics' fused RK4 gives, bit for bit, what ERKStep gives through the kernel's N_Vector: over random
// states (speeds below, at and above zero, -0.0 included; accelerations and jerks of both signs), for intervals of
// 1 s and 0.1 s and for 1, 3 and 10 substeps, compared after every interval. Whole runs through the fused path
// (the default) are checked by the golden runs and the CityFlow conformance tests, which did not change with it.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <random>
#include <vector>

#include "dynamics/integrator.hpp"
#include "kernel/model.hpp"

namespace kernel {
namespace {

void expect_paths_identical(std::int64_t interval_ms, std::uint32_t substeps) {
  constexpr std::uint32_t kVehicles = 1000;
  Model model;
  model.dynamics = DynamicsMode::ideal;
  model.interval_ms = interval_ms;
  model.substeps = substeps;
  model.max_running = kVehicles;
  Integrator fused(model, kVehicles, IdealPath::fused);
  Integrator sundials(model, kVehicles, IdealPath::sundials);
  std::mt19937_64 random(static_cast<std::uint64_t>(interval_ms * 100 + substeps));
  std::uniform_real_distribution<double> speed(-1.0, 30.0), accel(-5.0, 3.0), jerk(-10.0, 10.0), route(0.0, 1e4);
  std::vector<double> y(3 * kVehicles);
  for (std::uint32_t i = 0; i < kVehicles; ++i) {
    y[i] = route(random);
    y[kVehicles + i] = i % 10 == 0 ? 0.0 : (i % 10 == 1 ? -0.0 : speed(random));
    y[2 * kVehicles + i] = i % 7 == 0 ? 0.0 : accel(random);
  }
  std::vector<double> z = y;
  const long warm_up = fused.rhs_evaluations();  // ERKStep's allocating first step, taken by the constructor
  std::vector<double> control(kVehicles);
  const double dt = static_cast<double>(interval_ms) / 1000.0;
  for (int k = 0; k < 50; ++k) {
    for (double& u : control) u = jerk(random);
    const std::uint32_t count = kVehicles - static_cast<std::uint32_t>(k);  // the used prefix changes too
    fused.advance(y, count, control, k * dt);
    sundials.advance(z, count, control, k * dt);
    for (std::size_t j = 0; j < y.size(); ++j) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(y[j]), std::bit_cast<std::uint64_t>(z[j]))
          << "interval " << k << ", element " << j << ": fused " << y[j] << ", ERKStep " << z[j];
    }
  }
  EXPECT_EQ(fused.rhs_evaluations(), warm_up) << "the fused path called ERKStep";
  EXPECT_GE(sundials.rhs_evaluations(), warm_up + 50 * 4 * static_cast<long>(substeps));
}

TEST(IdealRk4, MatchesErkStepBitForBitAtOneSecond) { expect_paths_identical(1000, 1); }
TEST(IdealRk4, MatchesErkStepBitForBitWithSubsteps) {
  expect_paths_identical(1000, 3);
  expect_paths_identical(100, 10);
}

}  // namespace
}  // namespace kernel
