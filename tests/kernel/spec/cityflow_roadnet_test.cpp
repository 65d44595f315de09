// Tests for kernel/spec/cityflow_roadnet: every bundled roadnet loads (including the older LA form without
// `roads`), and each class of bad input is refused with one line naming the file, the JSON path and the reason.
#include "kernel/spec/cityflow_roadnet.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include "support/test_files.hpp"

namespace {

using imin_test::read_data_file;
using kernel::spec::load_cityflow_roadnet;
using kernel::spec::NetworkSpec;
using nlohmann::json;

// One signalised intersection I between virtual boundaries A and B; one lane per road; two phases.
json minimal_roadnet() {
  return json::parse(R"({"intersections": [
     {"id": "A", "point": {"x": -300, "y": 0}, "virtual": true, "roads": ["r_in"]},
     {"id": "I", "point": {"x": 0, "y": 0}, "virtual": false, "width": 10, "roads": ["r_in", "r_out"],
      "roadLinks": [{"type": "go_straight", "startRoad": "r_in", "endRoad": "r_out",
                     "laneLinks": [{"startLaneIndex": 0, "endLaneIndex": 0, "points": []}]}],
      "trafficLight": {"lightphases": [{"time": 30, "availableRoadLinks": [0]},
                                       {"time": 2.5, "availableRoadLinks": []}]}},
     {"id": "B", "point": {"x": 300, "y": 0}, "virtual": true, "roads": ["r_out"]}],
   "roads": [
     {"id": "r_in", "startIntersection": "A", "endIntersection": "I",
      "points": [{"x": -300, "y": 0}, {"x": 0, "y": 0}], "lanes": [{"width": 4, "maxSpeed": 16.67}]},
     {"id": "r_out", "startIntersection": "I", "endIntersection": "B",
      "points": [{"x": 0, "y": 0}, {"x": 300, "y": 0}], "lanes": [{"width": 4, "maxSpeed": 16.67}]}]})");
}

void expect_refused(const json& document, const std::string& expected_message) {
  const auto loaded = load_cityflow_roadnet(document.dump(), "net/roadnet.json");
  ASSERT_FALSE(loaded.ok()) << "accepted; expected: " << expected_message;
  EXPECT_EQ(loaded.error().message, expected_message);
  EXPECT_EQ(loaded.error().message.find('\n'), std::string::npos) << "an error is one line";
}

// Refuses the minimal roadnet with the value at JSON pointer `pointer` replaced by `value`.
void expect_refused_after_setting(const char* pointer, const json& value, const std::string& expected_message) {
  json document = minimal_roadnet();
  document[json::json_pointer(pointer)] = value;
  expect_refused(document, expected_message);
}

TEST(CityflowRoadnet, LoadsTheMinimalNetwork) {
  const auto loaded = load_cityflow_roadnet(minimal_roadnet().dump(), "roadnet.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const NetworkSpec& network = loaded.value();
  ASSERT_EQ(network.intersections.size(), 3u);
  ASSERT_EQ(network.roads.size(), 2u);
  const auto& signal = network.intersections[1];
  EXPECT_FALSE(signal.is_virtual);
  EXPECT_EQ(signal.width_m, 10.0);
  EXPECT_EQ(signal.roads, (std::vector<std::uint32_t>{0, 1}));
  ASSERT_EQ(signal.road_links.size(), 1u);
  EXPECT_EQ(signal.road_links[0].start_road, 0u);
  EXPECT_EQ(signal.road_links[0].end_road, 1u);
  ASSERT_EQ(signal.phases.size(), 2u);
  EXPECT_EQ(signal.phases[0].duration_ms, 30'000);
  EXPECT_EQ(signal.phases[1].duration_ms, 2'500);
  EXPECT_EQ(signal.phases[0].green_road_links, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(network.roads[1].lanes[0].max_speed_mps, 16.67);
}

TEST(CityflowRoadnet, LoadsEveryBundledRoadnet) {
  struct Expected {
    const char* file;
    std::size_t intersections, roads;
  };
  for (const Expected& expected : {Expected{"imingail_paper/hangzhou_4x4/roadnet.json", 32, 80},
                                   Expected{"imingail_paper/la_1x4/roadnet.json", 14, 23},
                                   Expected{"imingail_paper/hangzhou_1x1_kn_hz/roadnet.json", 5, 8},
                                   Expected{"cityflow_example_1x1/roadnet.json", 5, 8}}) {
    const auto loaded = load_cityflow_roadnet(read_data_file(expected.file), expected.file);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded.value().intersections.size(), expected.intersections) << expected.file;
    EXPECT_EQ(loaded.value().roads.size(), expected.roads) << expected.file;
  }
}

TEST(CityflowRoadnet, OlderFormWithoutRoadsDerivesThemFromTheRoads) {
  json document = minimal_roadnet();
  for (json& intersection : document["intersections"]) intersection.erase("roads");
  const auto loaded = load_cityflow_roadnet(document.dump(), "roadnet.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded.value().intersections[0].roads, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(loaded.value().intersections[1].roads, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(loaded.value().intersections[2].roads, (std::vector<std::uint32_t>{1}));
}

TEST(CityflowRoadnet, RefusesInvalidJsonWithLineAndColumn) {
  // The stray comma is line 2, column 13.
  const auto loaded = load_cityflow_roadnet("{\n  \"roads\": [,]\n}", "net/roadnet.json");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().message.rfind("net/roadnet.json:2:13: invalid JSON: ", 0), 0u) << loaded.error().message;
}

TEST(CityflowRoadnet, RefusesAMissingField) {
  json document = minimal_roadnet();
  document["roads"][1].erase("lanes");
  expect_refused(document, "net/roadnet.json: roads[1].lanes: missing (required field)");
  document = minimal_roadnet();
  document["intersections"][1].erase("trafficLight");
  expect_refused(document, "net/roadnet.json: intersections[1].trafficLight: missing (required field)");
}

TEST(CityflowRoadnet, RefusesAnIllTypedField) {
  expect_refused_after_setting("/roads/0/lanes/0/maxSpeed", "fast",
                               "net/roadnet.json: roads[0].lanes[0].maxSpeed: expected a number, got a string");
  expect_refused_after_setting("/intersections/0/virtual", 1,
                               "net/roadnet.json: intersections[0].virtual: expected true or false, got a number");
  expect_refused_after_setting("/roads", json::object(),
                               "net/roadnet.json: roads: expected an array, got an object");
  expect_refused_after_setting("/roads/0/id", "",
                               "net/roadnet.json: roads[0].id: expected a non-empty string");
}

TEST(CityflowRoadnet, RefusesNegativeOrZeroSizesAndSpeeds) {
  expect_refused_after_setting("/roads/0/lanes/0/maxSpeed", -5,
                               "net/roadnet.json: roads[0].lanes[0].maxSpeed: expected a number > 0, got -5");
  expect_refused_after_setting("/roads/1/lanes/0/width", 0,
                               "net/roadnet.json: roads[1].lanes[0].width: expected a number > 0, got 0");
  expect_refused_after_setting("/intersections/1/width", -1.5,
                               "net/roadnet.json: intersections[1].width: expected a number >= 0, got -1.5");
  expect_refused_after_setting("/intersections/1/trafficLight/lightphases/0/time", 0,
                               "net/roadnet.json: intersections[1].trafficLight.lightphases[0].time: expected a number > 0, got 0");
  // A time that rounds to no milliseconds would make the light cycle forever without advancing.
  expect_refused_after_setting("/intersections/1/trafficLight/lightphases/0/time", 0.0001,
                               "net/roadnet.json: intersections[1].trafficLight.lightphases[0].time: expected a phase time of at least 0.001 s");
}

TEST(CityflowRoadnet, RefusesUnknownAndDuplicateIds) {
  expect_refused_after_setting("/roads/0/startIntersection", "Z",
                               "net/roadnet.json: roads[0].startIntersection: unknown intersection id 'Z'");
  expect_refused_after_setting("/intersections/1/roadLinks/0/endRoad", "nope",
                               "net/roadnet.json: intersections[1].roadLinks[0].endRoad: unknown road id 'nope'");
  expect_refused_after_setting("/intersections/2/roads/0", "ghost",
                               "net/roadnet.json: intersections[2].roads[0]: unknown road id 'ghost'");
  expect_refused_after_setting("/roads/1/id", "r_in",
                               "net/roadnet.json: roads[1].id: duplicate road id 'r_in'");
  expect_refused_after_setting("/intersections/2/id", "A",
                               "net/roadnet.json: intersections[2].id: duplicate intersection id 'A'");
}

TEST(CityflowRoadnet, RefusesLinksThatDoNotFitTheRoads) {
  expect_refused_after_setting("/intersections/1/roadLinks/0/laneLinks/0/startLaneIndex", 3,
                               "net/roadnet.json: intersections[1].roadLinks[0].laneLinks[0].startLaneIndex: expected a whole "
                 "number in [0, 0], got 3");
  expect_refused_after_setting("/intersections/1/roadLinks/0/startRoad", "r_out",
                               "net/roadnet.json: intersections[1].roadLinks[0].startRoad: road does not end at this intersection");
  expect_refused_after_setting("/intersections/1/roadLinks/0/type", "u_turn",
                               "net/roadnet.json: intersections[1].roadLinks[0].type: expected \"go_straight\", \"turn_left\" or "
                 "\"turn_right\", got \"u_turn\"");
  expect_refused_after_setting("/intersections/1/trafficLight/lightphases/0/availableRoadLinks/0", 1,
                               "net/roadnet.json: intersections[1].trafficLight.lightphases[0].availableRoadLinks[0]: expected a "
                 "whole number in [0, 0], got 1");
  expect_refused_after_setting("/roads/0/points", json::array({{{"x", 0}, {"y", 0}}}),
                               "net/roadnet.json: roads[0].points: expected at least 2 points, got 1");
}

}  // namespace
