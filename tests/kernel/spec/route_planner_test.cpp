// Tests for kernel/spec/route_planner: driving lengths subtract intersection widths, anchors are joined by the
// shortest linked path, and anchors that no road link joins are reported by position.
#include "kernel/spec/route_planner.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kernel/spec/cityflow_roadnet.hpp"

namespace {

using kernel::spec::RoutePlanner;

// A -r1-> I1 =(r2: 100 m straight | r4: 300 m detour)=> I2 -r3-> B, with I1 and I2 10 m wide.
// With `equal_lengths`, r4 is a second straight 100 m road, so both paths cost the same.
kernel::spec::NetworkSpec two_way_choice(bool equal_lengths = false) {
  std::string text = R"({"intersections": [
    {"id": "A", "point": {"x": -100, "y": 0}, "virtual": true},
    {"id": "I1", "point": {"x": 0, "y": 0}, "virtual": false, "width": 10,
     "roadLinks": [{"type": "go_straight", "startRoad": "r1", "endRoad": "r2", "laneLinks": []},
                   {"type": "turn_left", "startRoad": "r1", "endRoad": "r4", "laneLinks": []}],
     "trafficLight": {"lightphases": [{"time": 30, "availableRoadLinks": [0, 1]}]}},
    {"id": "I2", "point": {"x": 100, "y": 0}, "virtual": false, "width": 10,
     "roadLinks": [{"type": "go_straight", "startRoad": "r2", "endRoad": "r3", "laneLinks": []},
                   {"type": "turn_right", "startRoad": "r4", "endRoad": "r3", "laneLinks": []}],
     "trafficLight": {"lightphases": [{"time": 30, "availableRoadLinks": [0, 1]}]}},
    {"id": "B", "point": {"x": 200, "y": 0}, "virtual": true}],
   "roads": [
    {"id": "r1", "startIntersection": "A", "endIntersection": "I1", "points": [{"x": -100, "y": 0}, {"x": 0, "y": 0}],
     "lanes": [{"width": 4, "maxSpeed": 10}]},
    {"id": "r2", "startIntersection": "I1", "endIntersection": "I2", "points": [{"x": 0, "y": 0}, {"x": 100, "y": 0}],
     "lanes": [{"width": 4, "maxSpeed": 10}]},
    {"id": "r3", "startIntersection": "I2", "endIntersection": "B", "points": [{"x": 100, "y": 0}, {"x": 200, "y": 0}],
     "lanes": [{"width": 4, "maxSpeed": 10}]},
    {"id": "r4", "startIntersection": "I1", "endIntersection": "I2",
     "points": [{"x": 0, "y": 0}, {"x": 0, "y": 100}, {"x": 100, "y": 100}, {"x": 100, "y": 0}],
     "lanes": [{"width": 4, "maxSpeed": 10}]}]})";
  if (equal_lengths) {
    const std::string detour = R"({"x": 0, "y": 0}, {"x": 0, "y": 100}, {"x": 100, "y": 100}, {"x": 100, "y": 0})";
    text.replace(text.find(detour), detour.size(), R"({"x": 0, "y": 0}, {"x": 100, "y": 0})");
  }
  const auto loaded = kernel::spec::load_cityflow_roadnet(text, "choice.json");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.value();
}

TEST(RoutePlanner, DrivingLengthSubtractsTheWidthOfNonVirtualEnds) {
  const auto network = two_way_choice();
  EXPECT_DOUBLE_EQ(kernel::spec::road_driving_length_m(network, 0), 90.0);   // r1: only I1 is a real junction
  EXPECT_DOUBLE_EQ(kernel::spec::road_driving_length_m(network, 1), 80.0);   // r2: both ends are
  EXPECT_DOUBLE_EQ(kernel::spec::road_driving_length_m(network, 3), 280.0);  // r4: the 300 m detour
}

TEST(RoutePlanner, JoinsAnchorsByTheShortestLinkedPath) {
  const auto network = two_way_choice();
  std::size_t unreachable = 99;
  const auto route = RoutePlanner(network).plan({0, 2}, &unreachable);
  ASSERT_TRUE(route.has_value());
  EXPECT_EQ(*route, (std::vector<std::uint32_t>{0, 1, 2}));
  // An anchor on the detour forces it.
  const auto detour = RoutePlanner(network).plan({0, 3, 2}, &unreachable);
  ASSERT_TRUE(detour.has_value());
  EXPECT_EQ(*detour, (std::vector<std::uint32_t>{0, 3, 2}));
  EXPECT_EQ(unreachable, 99u) << "success leaves the out-parameter alone";
}

TEST(RoutePlanner, EqualCostsChooseTheLowerRoadIndex) {
  const auto network = two_way_choice(/*equal_lengths=*/true);
  ASSERT_DOUBLE_EQ(kernel::spec::road_driving_length_m(network, 1), kernel::spec::road_driving_length_m(network, 3));
  const auto route = RoutePlanner(network).plan({0, 2}, nullptr);
  ASSERT_TRUE(route.has_value());
  EXPECT_EQ(*route, (std::vector<std::uint32_t>{0, 1, 2})) << "r2 (index 1) over the equally long r4 (index 3)";
}

TEST(RoutePlanner, ReportsTheFirstAnchorThatCannotBeReached) {
  const auto network = two_way_choice();
  std::size_t unreachable = 0;
  EXPECT_FALSE(RoutePlanner(network).plan({0, 2, 0}, &unreachable).has_value());
  EXPECT_EQ(unreachable, 2u);
  EXPECT_FALSE(RoutePlanner(network).plan({1, 3}, &unreachable).has_value()) << "r2 and r4 are parallel, not linked";
  EXPECT_EQ(unreachable, 1u);
}

}  // namespace
