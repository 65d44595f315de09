// CityFlow config.json -> ScenarioSpec, reading the files it names through the hal file seam.
#include "kernel/spec/cityflow_scenario.hpp"

#include <cmath>

#include "hal/file.hpp"
#include "json_field.hpp"
#include "kernel/spec/cityflow_flow.hpp"
#include "kernel/spec/cityflow_roadnet.hpp"
#include "kernel/spec/signal_plan.hpp"

namespace kernel::spec {
namespace {

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

bool is_file(const std::string& path) {
  std::size_t size = 0;
  return hal::file_size(path.c_str(), &size).ok;
}

// CityFlow joins `dir` and the file name by plain concatenation; a relative result is tried from the working
// directory first and then from the config's folder (so a bundled config works from anywhere).
std::string locate(const JsonField& field, const std::string& dir, const std::string& config_folder) {
  const std::string joined = dir + field.text();
  if (is_file(joined)) return joined;
  if (joined.front() == '/') field.fail("file '" + joined + "' not found");
  const std::string beside_config = config_folder + joined;
  if (is_file(beside_config)) return beside_config;
  // `dir` may be a folder name that only made sense on the machine that wrote the config.
  const std::string plain = config_folder + field.text();
  if (is_file(plain)) return plain;
  field.fail("file '" + joined + "' not found (looked in the working directory and in '" +
             (config_folder.empty() ? std::string("./") : config_folder) + "')");
}

template <class T>
T take(Expected<T> loaded) {
  if (!loaded.ok()) throw SpecFailure{loaded.error().message};
  return std::move(loaded).value();
}

// Loads the roadnet and the flows at the paths already set in `scenario`.
void load_network_and_flows(ScenarioSpec& scenario) {
  scenario.network =
      take(load_cityflow_roadnet(take(read_text_file(scenario.roadnet_path)), scenario.roadnet_path));
  scenario.flows =
      take(load_cityflow_flow(take(read_text_file(scenario.flow_path)), scenario.flow_path, scenario.network));
}

// Loads the signal plan at the path set in `scenario`, if any.
void load_signal_plan_file(ScenarioSpec& scenario) {
  if (!scenario.signal_plan_path.empty()) {
    scenario.signal_plan = take(load_signal_plan(take(read_text_file(scenario.signal_plan_path)),
                                                 scenario.signal_plan_path, scenario.network));
  }
}

ScenarioSpec read_scenario(const JsonField& config, const std::string& config_path) {
  ScenarioSpec scenario;
  const JsonField interval = config.member("interval");
  const double interval_s = interval.non_negative_number(true);
  if (interval_s > 3600.0) interval.fail("expected an interval of at most 3600 s");
  scenario.interval_ms = std::llround(interval_s * 1000.0);
  if (scenario.interval_ms == 0) interval.fail("expected an interval of at least 0.001 s");
  scenario.seed = static_cast<std::uint64_t>(config.member("seed").integer(0, 4'294'967'295));
  scenario.external_signal_control = config.member("rlTrafficLight").boolean();
  if (config.has("laneChange") && config.member("laneChange").boolean()) {
    config.member("laneChange").fail("lane changing is not supported by imin; set it to false");
  }
  // saveReplay, roadnetLogFile and replayLogFile describe CityFlow's viewer output: accepted, type-checked, unused.
  if (config.has("saveReplay")) config.member("saveReplay").boolean();

  const std::string dir = config.member("dir").text_or_empty();
  const std::string config_folder = folder_of(config_path);
  scenario.roadnet_path = locate(config.member("roadnetFile"), dir, config_folder);
  scenario.flow_path = locate(config.member("flowFile"), dir, config_folder);
  load_network_and_flows(scenario);
  if (config.has("signalPlanFile")) {
    scenario.signal_plan_path = locate(config.member("signalPlanFile"), dir, config_folder);
  }
  load_signal_plan_file(scenario);
  return scenario;
}

}  // namespace

Expected<std::string> read_text_file(const std::string& path) {
  std::size_t size = 0;
  const hal::FileResult sized = hal::file_size(path.c_str(), &size);
  if (!sized.ok) return Error{path + ": cannot read: " + sized.reason};
  std::string text(size, '\0');
  const hal::FileResult read = hal::read_file(path.c_str(), text.data(), size);
  if (!read.ok) return Error{path + ": cannot read: " + read.reason};
  return text;
}

Expected<ScenarioSpec> load_cityflow_scenario(const std::string& config_path) {
  const Expected<std::string> text = read_text_file(config_path);
  if (!text.ok()) return text.error();
  return parse_cityflow_scenario(text.value(), config_path);
}

Expected<ScenarioSpec> parse_cityflow_scenario(std::string_view text, const std::string& config_path) {
  try {
    const nlohmann::json document = parse_json_document(text, config_path);
    ScenarioSpec scenario = read_scenario(JsonField(document, config_path), config_path);
    scenario.name = config_path;
    return scenario;
  } catch (const SpecFailure& failure) {
    return Error{failure.message};
  }
}

Expected<ScenarioSpec> load_cityflow_files(const std::string& name, const std::string& roadnet_path,
                                         const std::string& flow_path, const std::string& signal_plan_path) {
  try {
    ScenarioSpec scenario;
    scenario.name = name;
    scenario.roadnet_path = roadnet_path;
    scenario.flow_path = flow_path;
    scenario.signal_plan_path = signal_plan_path;
    load_network_and_flows(scenario);
    load_signal_plan_file(scenario);
    return scenario;
  } catch (const SpecFailure& failure) {
    return Error{failure.message};
  }
}

}  // namespace kernel::spec
