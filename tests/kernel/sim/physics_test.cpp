// Physics checks that could fail: IDM's equilibrium spacing on a ring against the closed form, a Krauss vehicle
// stopping before a red light within its braking distance, CityFlow's standing queue with gaps of exactly
// minGap, and the ideal dynamics reproducing CityFlow's trapezoid position update to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/spec/cityflow_flow.hpp"
#include "kernel/spec/cityflow_roadnet.hpp"
#include "kernel/scenarios/builtin_scenarios.hpp"
#include "sim_fixtures.hpp"

namespace kernel {
namespace {

// CityFlow's minimal network (reference/cityflow-notes.md 1.2): A -> I (signalised, width 10) -> B, one lane of
// 300 m each way, a light whose first phase is red for `red_s` seconds.
spec::ScenarioSpec one_light(double red_s, int vehicles, double interval_s, double headway_s) {
  const std::string roadnet = R"({"intersections": [
   {"id": "A", "point": {"x": -300, "y": 0}, "virtual": true, "roads": ["r_in"]},
   {"id": "I", "point": {"x": 0, "y": 0}, "virtual": false, "width": 10, "roads": ["r_in", "r_out"],
    "roadLinks": [{"type": "go_straight", "startRoad": "r_in", "endRoad": "r_out",
                   "laneLinks": [{"startLaneIndex": 0, "endLaneIndex": 0, "points": []}]}],
    "trafficLight": {"lightphases": [{"time": )" + std::to_string(red_s) + R"(, "availableRoadLinks": []},
                                     {"time": 30, "availableRoadLinks": [0]}]}},
   {"id": "B", "point": {"x": 300, "y": 0}, "virtual": true, "roads": ["r_out"]}],
 "roads": [
   {"id": "r_in", "startIntersection": "A", "endIntersection": "I",
    "points": [{"x": -300, "y": 0}, {"x": 0, "y": 0}], "lanes": [{"width": 4, "maxSpeed": 16.67}]},
   {"id": "r_out", "startIntersection": "I", "endIntersection": "B",
    "points": [{"x": 0, "y": 0}, {"x": 300, "y": 0}], "lanes": [{"width": 4, "maxSpeed": 16.67}]}]})";
  const std::string flow = R"([{"vehicle": {"length": 5.0, "width": 2.0, "maxPosAcc": 2.0, "maxNegAcc": 4.5,
    "usualPosAcc": 2.0, "usualNegAcc": 4.5, "minGap": 2.5, "maxSpeed": 16.67, "headwayTime": )" +
                           std::to_string(headway_s) + R"(},
    "route": ["r_in", "r_out"], "interval": )" + std::to_string(interval_s) +
                           R"(, "startTime": 0, "endTime": )" + std::to_string((vehicles - 1) * interval_s) + "}]";
  spec::ScenarioSpec scenario;
  scenario.name = "one_light";
  Expected<spec::NetworkSpec> network = spec::load_cityflow_roadnet(roadnet, "roadnet.json");
  EXPECT_TRUE(network.ok()) << network.error().message;
  scenario.network = network.value();
  Expected<std::vector<spec::FlowSpec>> flows = spec::load_cityflow_flow(flow, "flow.json", scenario.network);
  EXPECT_TRUE(flows.ok()) << flows.error().message;
  scenario.flows = flows.value();
  return scenario;
}

Model build(const spec::ScenarioSpec& scenario, DriverKind driver, double duration_s) {
  ModelOptions options;
  options.driver = driver;
  options.duration_ms = static_cast<std::int64_t>(duration_s * 1000);
  options.krauss_sigma = 0.0;
  Expected<Model> model = build_model(scenario, options);
  EXPECT_TRUE(model.ok()) << model.error().message;
  return model.value();
}

TEST(Geometry, LanesAreShortenedByIntersectionWidthsAndLinksFollowTheBezier) {
  const Model model = build(one_light(100, 1, 1, 1.5), DriverKind::cityflow, 10);
  EXPECT_NEAR(model.drivables[0].length_m, 290.0, 1e-9);  // r_in_0: 300 - width 10
  EXPECT_NEAR(model.drivables[1].length_m, 290.0, 1e-9);
  ASSERT_EQ(model.drivables.size(), 3u);
  EXPECT_EQ(model.drivables[2].id, "r_in_0_TO_r_out_0");
  EXPECT_NEAR(model.drivables[2].length_m, 20.0, 1e-6);  // a straight Bezier across the 2 x 10 m junction
}

TEST(Physics, IdmSettlesAtTheClosedFormEquilibriumSpacingOnARing) {
  // 10 vehicles on a 300 m ring: gap s = 300 / 10 - 5 = 25 m; IDM's equilibrium speed v solves
  // s = (s0 + v T) / sqrt(1 - (v / v0)^delta).
  spec::ScenarioSpec ring = builtin_scenario("ring:10").value();
  const double length = 300.0;
  const double side = length / 4.0;
  ring.network.roads[0].points = {{0, 0}, {side, 0}, {side, side}, {0, side}, {0, 0}};
  spec::VehicleTypeSpec type;
  type.length_m = 5.0;
  type.max_accel_mps2 = 1.0;
  type.usual_decel_mps2 = 1.5;
  type.max_decel_mps2 = 9.0;
  type.min_gap_m = 2.0;
  type.headway_s = 1.5;
  type.max_speed_mps = 20.0;
  for (std::size_t k = 0; k < ring.placed_vehicles.size(); ++k) {
    ring.placed_vehicles[k].vehicle = type;
    ring.placed_vehicles[k].position_m = length - 30.0 * static_cast<double>(k) - (k % 2 == 0 ? 0.0 : 3.0);
  }
  const Model model = build(ring, DriverKind::idm, 3000);
  Simulator simulator(model);
  State state(model);
  for (int k = 0; k < 3000; ++k) simulator.step(state, nullptr);
  const double gap = length / 10.0 - type.length_m;
  double lo = 0.0, hi = type.max_speed_mps;  // bisection of the closed form
  for (int it = 0; it < 200; ++it) {
    const double v = 0.5 * (lo + hi);
    const double wanted = (type.min_gap_m + v * type.headway_s) / std::sqrt(1.0 - std::pow(v / type.max_speed_mps, 4));
    (wanted < gap ? lo : hi) = v;
  }
  const double v_eq = 0.5 * (lo + hi);
  for (std::uint32_t i = 0; i < state.counters().running; ++i) {
    EXPECT_NEAR(state.speed_mps()[i], v_eq, 1e-3) << "vehicle " << i;
  }
  EXPECT_NEAR(imin_test::smallest_gap_m(model, state), gap, 1e-2);
}

TEST(Physics, AKraussVehicleStopsBeforeARedLightWithinItsBrakingDistance) {
  const Model model = build(one_light(120, 1, 1, 1.0), DriverKind::krauss, 100);
  Simulator simulator(model);
  State state(model);
  const double stop_line = model.drivables[0].length_m;
  double braking_started_at = -1.0;
  double speed_then = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double before = state.counters().running > 0 ? state.speed_mps()[0] : 0.0;
    simulator.step(state, nullptr);
    if (std::getenv("IMIN_DEBUG")) std::printf("%d pos %.3f v %.3f d %u\n", k, state.position_m(0), state.speed_mps()[0], state.drivable()[0]);
    ASSERT_EQ(state.drivable()[0], 0u) << "passed the red light at step " << k + 1;
    ASSERT_LE(state.position_m(0), stop_line + 1e-9);
    if (braking_started_at < 0 && state.speed_mps()[0] < before - 1e-9) {
      braking_started_at = state.position_m(0);
      speed_then = before;
    }
  }
  EXPECT_EQ(state.speed_mps()[0], 0.0);
  const DriverParams& p = model.driver_params[0];
  const double braking_distance = speed_then * speed_then / (2.0 * p.decel_mps2);
  EXPECT_GT(braking_started_at, 0.0) << "it must have braked";
  EXPECT_LE(stop_line - braking_started_at, braking_distance + speed_then * 1.0 + 1e-6)
      << "it braked no earlier than one reaction interval before its braking distance";
  EXPECT_LT(stop_line - state.position_m(0), 3.0) << "it stopped close to the line";
}

TEST(Physics, ACityflowQueueBehindARedLightStandsWithGapsOfExactlyMinGap) {
  const Model model = build(one_light(200, 8, 3, 1.5), DriverKind::cityflow, 150);
  Simulator simulator(model);
  State state(model);
  for (int k = 0; k < 150; ++k) simulator.step(state, nullptr);
  ASSERT_EQ(state.counters().running, 8u);
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(state.speed_mps()[i], 0.0);
  std::uint32_t i = state.head()[0];
  EXPECT_GT(model.drivables[0].length_m - state.position_m(i), 0.0);
  EXPECT_LT(model.drivables[0].length_m - state.position_m(i), 2.0);  // CityFlow's first car: 0.74 m before
  for (; state.behind()[i] != kNone; i = state.behind()[i]) {
    const std::uint32_t next = state.behind()[i];
    EXPECT_NEAR(state.position_m(i) - 5.0 - state.position_m(next), 2.5, 1e-9);
  }
}

// Records consecutive points of each vehicle and checks x' - x = (v + v') dt / 2 (or v^2 / (2 maxNegAcc) when
// the decided speed went negative, which the relation then does not hold for, and the test skips).
class TrapezoidCheck final : public ObservationSink {
 public:
  explicit TrapezoidCheck(std::size_t vehicles) : last_(vehicles) {}
  void on_point(const DensePoint& p) override {
    Last& last = last_[p.ordinal];
    if (last.seen && p.time_ms == last.time_ms + 1000 && std::abs(last.next_speed - p.speed_mps) == 0.0) {
      const double expected = (last.speed + p.speed_mps) / 2.0;
      const double moved = p.route_m - last.route;
      if (!(p.speed_mps == 0.0 && moved < expected)) {  // braking to rest inside the step
        const double error = std::abs(moved - expected) / std::max(1.0, p.route_m);
        if (error > worst_ && std::getenv("IMIN_DEBUG")) {
          std::printf("vehicle %u t %lld: moved %.17g expected %.17g (v %.17g -> %.17g)\n", p.ordinal,
                      static_cast<long long>(p.time_ms), moved, expected, last.speed, p.speed_mps);
        }
        worst_ = std::max(worst_, error);
        ++checked_;
      }
    }
    last = {true, p.time_ms, p.route_m, p.speed_mps, p.next_speed_mps};
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  double worst_ = 0.0;
  std::size_t checked_ = 0;

 private:
  struct Last {
    bool seen = false;
    std::int64_t time_ms = 0;
    double route = 0, speed = 0, next_speed = 0;
  };
  std::vector<Last> last_;
};

TEST(Dynamics, IdealModeReproducesTheTrapezoidUpdateToRoundOff) {
  const Model model = imin_test::model_of("hangzhou_4x4", DriverKind::cityflow, 600);
  Simulator simulator(model);
  State state(model);
  TrapezoidCheck check(model.spawns.size());
  for (int k = 0; k < 600; ++k) simulator.step(state, &check);
  EXPECT_GT(check.checked_, 100000u);
  EXPECT_LT(check.worst_, 1e-14) << "relative to the route distance";
}

TEST(Dynamics, LaggedModeRespondsLaterThanIdealButArrives) {
  ModelOptions options;
  options.dynamics = DynamicsMode::lagged;
  const Model lagged = imin_test::model_of("intersection", DriverKind::cityflow, 300, options);
  const Model ideal = imin_test::model_of("intersection", DriverKind::cityflow, 300);
  Simulator a(lagged), b(ideal);
  State sa(lagged), sb(ideal);
  for (int k = 0; k < 5; ++k) {
    a.step(sa, nullptr);
    b.step(sb, nullptr);
  }
  EXPECT_LT(sa.route_m()[0], sb.route_m()[0]) << "the actuator lag delays the first vehicle";
  EXPECT_GT(sa.route_m()[0], 0.0);
  for (int k = 5; k < 300; ++k) a.step(sa, nullptr);
  EXPECT_GT(sa.counters().finished, 0u);
}

}  // namespace
}  // namespace kernel
