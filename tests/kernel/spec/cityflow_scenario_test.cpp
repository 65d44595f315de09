// Tests for kernel/spec/cityflow_scenario: a config.json and the files it names load as one scenario, paths
// resolve as documented, and bad configs or files are refused with one line naming the file and the field.
#include "kernel/spec/cityflow_scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/test_files.hpp"

namespace {

using kernel::spec::load_cityflow_scenario;
using nlohmann::json;

const std::string kData = std::string(IMIN_SOURCE_DIR) + "/data/";

class CityflowScenario : public testing::Test {
 protected:

  // A config for the paper's LA 1x4 with its signal plan, naming the bundled files through an absolute `dir`.
  static json la_config() {
    return json{{"interval", 1.0},         {"seed", 0},
                {"dir", kData + "imingail_paper/la_1x4/"},
                {"roadnetFile", "roadnet.json"}, {"flowFile", "flow.json"},
                {"signalPlanFile", "signal_plan.txt"},
                {"rlTrafficLight", true},   {"laneChange", false},
                {"saveReplay", false}};
  }
  std::string write_config(const json& config) {
    const std::string path = (folder_ / "config.json").string();
    std::ofstream(path) << config.dump(2);
    return path;
  }
  void expect_refused(const json& config, const std::string& message_after_path) {
    const std::string path = write_config(config);
    const auto loaded = load_cityflow_scenario(path);
    ASSERT_FALSE(loaded.ok()) << "accepted; expected: " << message_after_path;
    EXPECT_EQ(loaded.error().message, path + ": " + message_after_path);
  }
  imin_test::ScratchFolder scratch_{"imin_scenario"};
  const std::filesystem::path& folder_ = scratch_.path();
};

TEST_F(CityflowScenario, LoadsTheBundledCityflowExampleWhoseDirIsStale) {
  // Its `dir` is "examples/", a folder of CityFlow's repository: the files are found beside the config instead.
  const auto loaded = load_cityflow_scenario(kData + "cityflow_example_1x1/config.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded.value().interval_ms, 1000);
  EXPECT_FALSE(loaded.value().external_signal_control);
  EXPECT_EQ(loaded.value().network.roads.size(), 8u);
  EXPECT_EQ(loaded.value().flows.size(), 12u);
  EXPECT_FALSE(loaded.value().signal_plan.has_value());
}

TEST_F(CityflowScenario, LoadsLaWithItsSignalPlan) {
  const auto loaded = load_cityflow_scenario(write_config(la_config()));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_TRUE(loaded.value().external_signal_control);
  EXPECT_EQ(loaded.value().flows.size(), 2216u);
  ASSERT_TRUE(loaded.value().signal_plan.has_value());
  EXPECT_EQ(loaded.value().signal_plan->intersections.size(), 4u);
  EXPECT_EQ(loaded.value().signal_plan_path, kData + "imingail_paper/la_1x4/signal_plan.txt");
}

TEST_F(CityflowScenario, RelativeDirResolvesBesideTheConfig) {
  std::filesystem::create_directories(folder_ / "net");
  std::filesystem::copy_file(kData + "cityflow_example_1x1/roadnet.json", folder_ / "net" / "roadnet.json");
  std::filesystem::copy_file(kData + "cityflow_example_1x1/flow.json", folder_ / "net" / "flow.json");
  json config = la_config();
  config["dir"] = "net/";
  config.erase("signalPlanFile");
  const auto loaded = load_cityflow_scenario(write_config(config));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded.value().roadnet_path, (folder_ / "net" / "roadnet.json").string());
}

TEST_F(CityflowScenario, RefusesBadConfigFields) {
  json config = la_config();
  config.erase("rlTrafficLight");
  expect_refused(config, "rlTrafficLight: missing (required field)");
  config = la_config();
  config["interval"] = 0;
  expect_refused(config, "interval: expected a number > 0, got 0");
  config = la_config();
  config["seed"] = -3;
  expect_refused(config, "seed: expected a whole number in [0, 4294967295], got -3");
  config = la_config();
  config["laneChange"] = true;
  expect_refused(config, "laneChange: lane changing is not supported by imin; set it to false");
  config = la_config();
  config["flowFile"] = "missing_flow.json";
  expect_refused(config, "flowFile: file '" + kData + "imingail_paper/la_1x4/missing_flow.json' not found");
  config = la_config();
  config["dir"] = "";
  config["roadnetFile"] = "nowhere/roadnet.json";
  expect_refused(config, "roadnetFile: file 'nowhere/roadnet.json' not found (looked in the working directory and in '" +
                             folder_.string() + "/')");
}

TEST_F(CityflowScenario, ErrorsInsideNamedFilesNameThoseFiles) {
  std::filesystem::create_directories(folder_ / "net");
  std::ofstream(folder_ / "net" / "roadnet.json") << R"({"intersections": [], "roads": [{"id": "r"}]})";
  std::ofstream(folder_ / "net" / "flow.json") << "[]";
  json config = la_config();
  config["dir"] = (folder_ / "net").string() + "/";
  const auto loaded = load_cityflow_scenario(write_config(config));
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().message,
            (folder_ / "net" / "roadnet.json").string() + ": roads[0].startIntersection: missing (required field)");
}

TEST_F(CityflowScenario, RefusesAMissingOrMalformedConfig) {
  const std::string absent = (folder_ / "absent.json").string();
  const auto missing = load_cityflow_scenario(absent);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, absent + ": cannot read: no such file");
  const std::string path = (folder_ / "config.json").string();
  std::ofstream(path) << "{\"interval\": 1.0,";
  const auto malformed = load_cityflow_scenario(path);
  ASSERT_FALSE(malformed.ok());
  EXPECT_EQ(malformed.error().message.rfind(path + ":1:18: invalid JSON: ", 0), 0u) << malformed.error().message;
}

}  // namespace
