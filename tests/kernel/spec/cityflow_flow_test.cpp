// Tests for kernel/spec/cityflow_flow: bundled flows load with the right counts and units, and each class of bad
// input is refused with one line naming the file, the JSON path and the reason.
#include "kernel/spec/cityflow_flow.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "kernel/spec/cityflow_roadnet.hpp"
#include "support/test_files.hpp"

namespace {

using imin_test::read_data_file;
using kernel::spec::load_cityflow_flow;
using kernel::spec::load_cityflow_roadnet;
using kernel::spec::NetworkSpec;
using nlohmann::json;

NetworkSpec bundled_network(const std::string& folder) {
  auto loaded = load_cityflow_roadnet(read_data_file(folder + "/roadnet.json"), folder + "/roadnet.json");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return std::move(loaded).value();
}

json minimal_flow() {
  return json::parse(R"([{"vehicle": {"length": 5.0, "width": 2.0, "maxPosAcc": 2.0, "maxNegAcc": 4.5,
      "usualPosAcc": 2.0, "usualNegAcc": 4.5, "minGap": 2.5, "maxSpeed": 16.67, "headwayTime": 1.5},
      "route": ["road_0_1_0", "road_1_1_0"], "interval": 5.0, "startTime": 0, "endTime": 300}])");
}

void expect_refused(const json& document, const NetworkSpec& network, const std::string& expected_message) {
  const auto loaded = load_cityflow_flow(document.dump(), "net/flow.json", network);
  ASSERT_FALSE(loaded.ok()) << "accepted; expected: " << expected_message;
  EXPECT_EQ(loaded.error().message, expected_message);
}

TEST(CityflowFlow, LoadsBundledFlowsWithTheirCountsAndUnits) {
  struct Expected {
    const char* folder;
    std::size_t flows;
  };
  for (const Expected& expected : {Expected{"imingail_paper/hangzhou_4x4", 2983}, Expected{"imingail_paper/la_1x4", 2216},
                                   Expected{"imingail_paper/hangzhou_1x1_kn_hz", 827},
                                   Expected{"cityflow_example_1x1", 12}}) {
    const NetworkSpec network = bundled_network(expected.folder);
    const std::string file = std::string(expected.folder) + "/flow.json";
    const auto loaded = load_cityflow_flow(read_data_file(file), file, network);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded.value().size(), expected.flows) << expected.folder;
  }
  // LA's first flow (data/imingail_paper/la_1x4/flow.json): one vehicle at t = 0 along five roads.
  const NetworkSpec la = bundled_network("imingail_paper/la_1x4");
  const auto flows = load_cityflow_flow(read_data_file("imingail_paper/la_1x4/flow.json"), "flow.json", la);
  ASSERT_TRUE(flows.ok());
  const auto& first = flows.value().front();
  EXPECT_EQ(first.vehicle.max_accel_mps2, 4.83);
  EXPECT_EQ(first.vehicle.length_m, 5.64);
  EXPECT_EQ(first.route_anchors.size(), 5u);
  EXPECT_EQ(first.route_roads, first.route_anchors) << "LA's routes list every road";
  EXPECT_EQ(la.roads[first.route_anchors[0]].id, "road_1_0_1");
  EXPECT_EQ(first.interval_ms, 1000);
  EXPECT_EQ(first.start_ms, 0);
  EXPECT_EQ(first.end_ms, 0);
}

class CityflowFlowErrors : public testing::Test {
 protected:
  NetworkSpec network_ = bundled_network("cityflow_example_1x1");
};

TEST_F(CityflowFlowErrors, OptionalTimesTakeCityflowDefaults) {
  json document = minimal_flow();
  document[0].erase("startTime");
  document[0].erase("endTime");
  const auto loaded = load_cityflow_flow(document.dump(), "flow.json", network_);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded.value()[0].start_ms, 0);
  EXPECT_EQ(loaded.value()[0].end_ms, -1);
}

TEST_F(CityflowFlowErrors, RefusesMissingAndIllTypedFields) {
  json document = minimal_flow();
  document[0]["vehicle"].erase("headwayTime");
  expect_refused(document, network_, "net/flow.json: [0].vehicle.headwayTime: missing (required field)");
  document = minimal_flow();
  document[0]["interval"] = "5";
  expect_refused(document, network_, "net/flow.json: [0].interval: expected a number, got a string");
  document = minimal_flow();
  document[0]["startTime"] = 1.5;
  expect_refused(document, network_, "net/flow.json: [0].startTime: expected a whole number, got 1.5");
  expect_refused(json::object(), network_, "net/flow.json: (document): expected an array, got an object");
}

TEST_F(CityflowFlowErrors, RefusesOutOfRangeNumbers) {
  json document = minimal_flow();
  document[0]["vehicle"]["maxSpeed"] = -1;
  expect_refused(document, network_, "net/flow.json: [0].vehicle.maxSpeed: expected a number > 0, got -1");
  document = minimal_flow();
  document[0]["vehicle"]["minGap"] = -0.5;
  expect_refused(document, network_, "net/flow.json: [0].vehicle.minGap: expected a number >= 0, got -0.5");
  document = minimal_flow();
  document[0]["interval"] = 0;
  expect_refused(document, network_, "net/flow.json: [0].interval: expected a number > 0, got 0");
  document = minimal_flow();
  document[0]["endTime"] = -7;
  expect_refused(document, network_, "net/flow.json: [0].endTime: expected a whole number in [-1, 100000000], got -7");
  document = minimal_flow();
  document[0]["startTime"] = 50;
  document[0]["endTime"] = 10;
  expect_refused(document, network_, "net/flow.json: [0].endTime: expected endTime >= startTime (50) or -1");
}

TEST_F(CityflowFlowErrors, RefusesRoutesThatDoNotConnect) {
  json document = minimal_flow();
  // road_0_1_0 enters the junction and road_1_0_1 leaves it the other way: no road link joins them backwards.
  document[0]["route"] = json::array({"road_1_1_0", "road_0_1_0"});
  expect_refused(document, network_,
                 "net/flow.json: [0].route[1]: road 'road_0_1_0' cannot be reached from road 'road_1_1_0' through "
                 "the network's road links");
}

TEST_F(CityflowFlowErrors, RefusesUnknownAndEmptyRoutes) {
  json document = minimal_flow();
  document[0]["route"][1] = "road_9_9_9";
  expect_refused(document, network_, "net/flow.json: [0].route[1]: unknown road id 'road_9_9_9'");
  document = minimal_flow();
  document[0]["route"] = json::array();
  expect_refused(document, network_, "net/flow.json: [0].route: expected at least one road");
}

}  // namespace

// One test per class of bad flow input; each message names the file, the JSON path and what was expected.
TEST(CityflowFlow, RefusesEachClassOfBadInput) {
  const NetworkSpec network = bundled_network("cityflow_example_1x1");
  json missing = minimal_flow();
  missing[0]["vehicle"].erase("minGap");
  expect_refused(missing, network, "net/flow.json: [0].vehicle.minGap: missing (required field)");
  json ill_typed = minimal_flow();
  ill_typed[0]["interval"] = "5";
  expect_refused(ill_typed, network, "net/flow.json: [0].interval: expected a number, got a string");
  json empty_number = minimal_flow();
  empty_number[0]["vehicle"]["maxSpeed"] = "";
  expect_refused(empty_number, network, "net/flow.json: [0].vehicle.maxSpeed: expected a number, got an empty string");
  json unknown_road = minimal_flow();
  unknown_road[0]["route"][1] = "road_9_9_9";
  expect_refused(unknown_road, network, "net/flow.json: [0].route[1]: unknown road id 'road_9_9_9'");
  json disconnected = minimal_flow();
  disconnected[0]["route"] = json::array({"road_1_1_0", "road_0_1_0"});
  expect_refused(disconnected, network, "net/flow.json: [0].route[1]: road 'road_0_1_0' cannot be reached from road 'road_1_1_0' through the network's road links");
  json negative = minimal_flow();
  negative[0]["vehicle"]["maxSpeed"] = -3.0;
  expect_refused(negative, network, "net/flow.json: [0].vehicle.maxSpeed: expected a number > 0, got -3.0");
}

TEST(CityflowFlow, RefusesANonFiniteNumber) {
  const NetworkSpec network = bundled_network("cityflow_example_1x1");
  std::string text = minimal_flow().dump();
  const std::string finite = "\"interval\":5.0";
  ASSERT_NE(text.find(finite), std::string::npos) << text;
  text.replace(text.find(finite), finite.size(), "\"interval\":1e999");
  const auto loaded = load_cityflow_flow(text, "net/flow.json", network);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().message, "net/flow.json:1:28: invalid JSON: number 1e999 is not finite; expected a finite number");
}
