// The model builder: what it computes (lanes, links, paths, spawns, capacity) and what it refuses, each refusal
// one line naming the file and the field.
#include "kernel/model_builder.hpp"

#include <gtest/gtest.h>

#include "kernel/random/mt19937.hpp"
#include "kernel/scenarios/builtin_scenarios.hpp"
#include "kernel/spec/cityflow_roadnet.hpp"
#include "sim_fixtures.hpp"

namespace kernel {
namespace {

TEST(Mt19937, MatchesTheStandardsKnownValue) {
  random::Mt19937 engine;  // default seed 5489
  std::uint32_t value = 0;
  for (int i = 0; i < 10000; ++i) value = engine();
  EXPECT_EQ(value, 4123659995u);  // [rand.predef]: the 10000th invocation of a default-constructed mt19937
}

TEST(ModelBuilder, TheRingIsOneLoopingLaneOf230MetresWith22EvenlySpacedVehicles) {
  const Model model = imin_test::model_of("ring", DriverKind::idm, 300);
  ASSERT_EQ(model.lane_count, 1u);
  EXPECT_NEAR(model.drivables[0].length_m, 230.0, 1e-9);
  ASSERT_EQ(model.spawns.size(), 22u);
  EXPECT_TRUE(model.paths[0].loops);
  EXPECT_NEAR(model.spawns[0].placed_position_m - model.spawns[1].placed_position_m, 230.0 / 22.0, 1e-9);
  EXPECT_EQ(model.driver_params[0].accel_mps2, 2.6);
  EXPECT_EQ(model.driver_params[0].min_gap_m, 0.0);
}

TEST(ModelBuilder, TheIntersectionHasTwelve300MetreLanesInAndOneSignal) {
  const Model model = imin_test::model_of("intersection", DriverKind::cityflow, 300);
  EXPECT_EQ(model.lane_count, 24u);  // 8 roads x 3 lanes
  EXPECT_EQ(model.signals.size(), 1u);
  for (std::uint32_t lane = 0; lane < model.lane_count; ++lane) {
    EXPECT_NEAR(model.drivables[lane].length_m, 300.0, 1e-9) << model.drivables[lane].id;
  }
  // 300 veh/lane/h West-East both ways and 90 South-North: one every 12 s and one every 40 s on each lane.
  std::size_t west_east = 0;
  for (const Spawn& spawn : model.spawns) west_east += (spawn.flow / 3) % 2 == 0 ? 1u : 0u;
  EXPECT_EQ(west_east, 2u * 3 * 25);                                  // 0, 12, ..., 288 s
  EXPECT_EQ(model.spawns.size() - west_east, 2u * 3 * 8);             // 0, 40, ..., 280 s
}

TEST(ModelBuilder, SpawnTimesFollowCityFlowsFlowClock) {
  // interval 5 s from 0 to 300 s inclusive: 61 vehicles per flow, at 0, 5, ..., 300.
  const Model model = imin_test::model_of("cityflow_example", DriverKind::cityflow, 301);
  std::size_t first_flow = 0;
  for (const Spawn& spawn : model.spawns) first_flow += spawn.flow == 0 ? 1u : 0u;
  EXPECT_EQ(first_flow, 61u);
  EXPECT_EQ(model.spawns.back().time_ms, 300'000);
}

TEST(ModelBuilder, RefusesALaneWithNoLengthLeftAfterTheIntersectionWidths) {
  const std::string roadnet = R"({"intersections": [
   {"id": "A", "point": {"x": 0, "y": 0}, "virtual": true, "roads": ["r"]},
   {"id": "I", "point": {"x": 8, "y": 0}, "virtual": false, "width": 10, "roads": ["r"], "roadLinks": [],
    "trafficLight": {"lightphases": [{"time": 30, "availableRoadLinks": []}]}}],
   "roads": [{"id": "r", "startIntersection": "A", "endIntersection": "I",
    "points": [{"x": 0, "y": 0}, {"x": 8, "y": 0}], "lanes": [{"width": 4, "maxSpeed": 10}]}]})";
  spec::ScenarioSpec scenario;
  scenario.name = "short";
  scenario.roadnet_path = "short/roadnet.json";
  scenario.network = spec::load_cityflow_roadnet(roadnet, scenario.roadnet_path).value();
  const Expected<Model> model = build_model(scenario, ModelOptions{});
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message,
            "short/roadnet.json: roads[0] (r): lane length -2 m after the widths of A and I; expected a positive "
            "length");
}

TEST(ModelBuilder, RefusesMoreVehiclesThanALaneCanHold) {
  spec::ScenarioSpec ring = builtin_scenario("ring").value();
  ring.placed_vehicles.resize(50, ring.placed_vehicles.front());
  const Expected<Model> model = build_model(ring, ModelOptions{});
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message,
            "scenario ring: 50 vehicles on lane ring_0 need 250 m; expected at most 46 vehicles, the capacity of its "
            "230 m");
}

TEST(ModelBuilder, RefusesLaggedSubstepsThatRk4CannotIntegrateStably) {
  // A 5 s interval in one substep is 10 actuator lags: RK4 would diverge (SUNDIALS stopped the run with "too much
  // accuracy requested" at t = 25 s on cityflow_example). Four substeps (1.25 s, 2.5 lags) are the most allowed.
  spec::ScenarioSpec scenario = spec::load_scenario("cityflow_example").value();
  scenario.interval_ms = 5000;
  ModelOptions options;
  options.driver = DriverKind::idm;
  options.dynamics = DynamicsMode::lagged;
  options.duration_ms = 60'000;
  options.substeps = 1;
  const Expected<Model> diverging = build_model(scenario, options);
  ASSERT_FALSE(diverging.ok());
  EXPECT_EQ(diverging.error().message,
            "--substeps 1: substeps of 5 s are beyond what RK4 integrates stably for the lagged dynamics (at most 2.5 x "
            "the actuator lag of 0.5 s = 1.25 s); expected at least 4 substeps per interval of 5 s, or 0 (automatic)");
  options.substeps = 4;
  const Expected<Model> stable = build_model(scenario, options);
  ASSERT_TRUE(stable.ok()) << stable.error().message;
  Simulator simulator(stable.value());
  State state(stable.value());
  for (int k = 0; k < 12; ++k) simulator.step(state, nullptr);
  for (std::uint32_t i = 0; i < state.counters().running; ++i) {
    EXPECT_TRUE(std::isfinite(state.speed_mps()[i]) && state.speed_mps()[i] < 40.0) << state.speed_mps()[i];
  }
  options.substeps = 0;  // automatic: 10 per second
  EXPECT_TRUE(build_model(scenario, options).ok());
}

TEST(ModelBuilder, RefusesMoreVehiclesThanTheVehicleCapacity) {
  ModelOptions options;
  options.max_vehicles = 1000;
  options.duration_ms = 3'600'000;
  const Expected<Model> model = build_model(spec::load_scenario("hangzhou_4x4").value(), options);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().message.find("hangzhou_4x4/flow.json: the flows create more than 1000 vehicles in 3600 s; "
                                       "expected at most the vehicle capacity (--max-vehicles)"),
            std::string::npos)
      << model.error().message;
}

TEST(ModelBuilder, ComputesTheNetworkCapacityAndNeverExceedsTheSpawnCount) {
  const Model hangzhou = imin_test::model_of("hangzhou_4x4", DriverKind::cityflow, 3600);
  EXPECT_EQ(hangzhou.spawns.size(), 2983u);
  EXPECT_EQ(hangzhou.max_running, 2983u);  // the network could hold more than ever spawn
  const Model ring = imin_test::model_of("ring", DriverKind::idm, 10);
  EXPECT_EQ(ring.max_running, 22u);
}

TEST(CameraOptions, ParsesThePresetsAndRefusesEverythingElse) {
  EXPECT_EQ(parse_camera_options("signals").value().kind, CameraOptions::Kind::signals);
  EXPECT_EQ(parse_camera_options("points:0,57.5").value().points_m, (std::vector<double>{0.0, 57.5}));
  EXPECT_EQ(parse_camera_options("rate:0.2").value().keep_probability, 0.2);
  for (const char* bad : {"rate:0", "rate:1.5", "rate:", "points:", "points:a", "points:1,,2", "everywhere",
                          "rate:nan", "points:-3"}) {
    const Expected<CameraOptions> parsed = parse_camera_options(bad);
    ASSERT_FALSE(parsed.ok()) << bad;
    EXPECT_EQ(parsed.error().message, std::string("--cameras ") + bad +
                                          ": expected none, signals, points:A,B,... (metres) or rate:p (0 < p <= 1)");
  }
}

TEST(BuiltinScenarios, RefuseMalformedParameters) {
  EXPECT_EQ(builtin_scenario("grid:0x3").error().message, "--scenario grid:0x3: expected grid:RxC with R and C from 1 to 100");
  EXPECT_EQ(builtin_scenario("ring:x").error().message,
            "--scenario ring:x: expected ring:N with N a positive number of vehicles");
  EXPECT_EQ(builtin_scenario("grid:2x3").value().network.intersections.size(), 6u + 10u);
}

TEST(SignalCameras, SitThirtyToSeventyFiveMetresBeforeEveryStopLine) {
  ModelOptions options;
  options.cameras.kind = CameraOptions::Kind::signals;
  const Model model = imin_test::model_of("intersection", DriverKind::cityflow, 10, options);
  std::size_t zones = 0;
  for (const CameraZone& zone : model.camera_zones) {
    EXPECT_NEAR(zone.from_m, 225.0, 1e-9);
    EXPECT_NEAR(zone.to_m, 270.0, 1e-9);
    ++zones;
  }
  EXPECT_EQ(zones, 12u);  // the 12 incoming lanes
}

}  // namespace
}  // namespace kernel
