// CityFlow conformance: the `cityflow` driver with ideal dynamics on CityFlow's own inputs must reproduce what
// CityFlow 81ee0f4 gives on this machine (reference/cityflow-notes.md; measured by the research helper with
// interval 1 s, 3,600 steps, lane change off, the roadnet's fixed phase times): vehicles that entered the
// network, vehicles that left it, and the mean travel time of those that left, each within 2 %.
#include <gtest/gtest.h>

#include <cstdio>

#include "kernel/model_builder.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"

namespace kernel {
namespace {

struct Outcome {
  std::uint32_t entered = 0;
  std::uint32_t left = 0;
  double mean_travel_s = 0.0;
};

Outcome run_cityflow(const std::string& dataset) {
  spec::Loaded<spec::ScenarioSpec> scenario = spec::load_scenario(dataset);
  EXPECT_TRUE(scenario.ok()) << scenario.error().message;
  ModelOptions options;
  options.duration_ms = 3'600'000;
  options.driver = DriverKind::cityflow;
  options.use_signal_plan = false;  // the roadnet's own fixed phase times
  spec::Loaded<Model> model = build_model(scenario.value(), options);
  EXPECT_TRUE(model.ok()) << model.error().message;
  Simulator simulator(model.value());
  State state(model.value());
  for (int step = 0; step < 3600; ++step) simulator.step(state, nullptr);
  const StateCounters& c = state.counters();
  Outcome outcome{c.entered, c.finished, c.finished == 0 ? 0.0 : c.finished_travel_ms / 1000.0 / c.finished};
  std::printf("%s: entered %u, left %u, mean travel %.1f s, interventions %llu, vehicle-steps %llu\n",
              dataset.c_str(), outcome.entered, outcome.left, outcome.mean_travel_s,
              static_cast<unsigned long long>(c.collision_interventions),
              static_cast<unsigned long long>(c.vehicle_steps));
  return outcome;
}

void expect_within_two_percent(double ours, double cityflow, const char* what) {
  EXPECT_LE(std::abs(ours - cityflow), 0.02 * cityflow) << what << ": imin " << ours << ", CityFlow " << cityflow;
}

TEST(CityflowConformance, Hangzhou4x4MatchesCityFlow) {
  const Outcome outcome = run_cityflow("hangzhou_4x4");
  expect_within_two_percent(outcome.entered, 2946, "vehicles entered");
  expect_within_two_percent(outcome.left, 2508, "vehicles left");
  expect_within_two_percent(outcome.mean_travel_s, 513.8, "mean travel time (s)");
}

TEST(CityflowConformance, CityflowExample1x1MatchesCityFlow) {
  const Outcome outcome = run_cityflow("cityflow_example");
  expect_within_two_percent(outcome.entered, 8558, "vehicles entered");
  expect_within_two_percent(outcome.left, 8248, "vehicles left");
  expect_within_two_percent(outcome.mean_travel_s, 112.0, "mean travel time (s)");
}

}  // namespace
}  // namespace kernel
