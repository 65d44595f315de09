// Helpers of the simulation tests: a Model from a scenario name and driver, and invariants checked on a State.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kernel/model_builder.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"

namespace imin_test {

// The Model of scenario `name` driven by `driver` for `duration_s`, with `options` for everything else; a failed
// load or build fails the test and returns an empty Model.
inline kernel::Model model_of(const std::string& name, kernel::DriverKind driver, double duration_s,
                              kernel::ModelOptions options = {}) {
  kernel::Expected<kernel::spec::ScenarioSpec> scenario = kernel::spec::load_scenario(name);
  if (!scenario.ok()) {
    ADD_FAILURE() << scenario.error().message;
    return {};
  }
  options.driver = driver;
  options.duration_ms = static_cast<std::int64_t>(duration_s * 1000.0);
  kernel::Expected<kernel::Model> model = kernel::build_model(scenario.value(), options);
  if (!model.ok()) {
    ADD_FAILURE() << model.error().message;
    return {};
  }
  return std::move(model).value();
}

// The smallest gap between consecutive vehicles on any drivable of `state` (front of the follower to the back of
// the one ahead), metres; +inf when no drivable holds two vehicles.
inline double smallest_gap_m(const kernel::Model& model, const kernel::State& state) {
  double smallest = HUGE_VAL;
  for (std::uint32_t d = 0; d < model.drivables.size(); ++d) {
    for (std::uint32_t i = state.head()[d]; i != kernel::kNone; i = state.behind()[i]) {
      const std::uint32_t ahead = state.ahead()[i];
      if (ahead == kernel::kNone) continue;
      const double length = model.type_of(state.ordinal()[ahead]).length_m;
      smallest = std::min(smallest, state.position_m(ahead) - length - state.position_m(i));
    }
  }
  return smallest;
}

// Vehicles by status from the per-spawn records, against the counters: spawned = waiting + running + finished.
inline void expect_vehicles_conserved(const kernel::State& state) {
  std::uint32_t waiting = 0, running = 0, finished = 0;
  for (const kernel::VehicleStatus status : state.status()) {
    waiting += status == kernel::VehicleStatus::waiting ? 1u : 0u;
    running += status == kernel::VehicleStatus::running ? 1u : 0u;
    finished += status == kernel::VehicleStatus::finished ? 1u : 0u;
  }
  const kernel::StateCounters& c = state.counters();
  ASSERT_EQ(c.next_spawn, waiting + running + finished) << "at tick " << c.tick;
  ASSERT_EQ(c.waiting, waiting) << "at tick " << c.tick;
  ASSERT_EQ(c.running, running) << "at tick " << c.tick;
  ASSERT_EQ(c.finished, finished) << "at tick " << c.tick;
}

}  // namespace imin_test
