#include "formats/run_spec.hpp"

#include <charconv>
#include <cmath>

#include "formats/krauss_model_file.hpp"
#include "kernel/canonical_hash.hpp"
#include "kernel/scenarios/builtin_scenarios.hpp"
#include "kernel/scenarios/scenario_realisation.hpp"
#include "kernel/spec/cityflow_scenario.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "learner/methods/krauss_calibration.hpp"

#include <optional>

namespace imin_app {
namespace {

using kernel::Error;
using kernel::Expected;

bool parse_driver(const std::string& name, kernel::DriverKind* kind) {
  if (name == "cityflow")
    *kind = kernel::DriverKind::cityflow;
  else if (name == "krauss")
    *kind = kernel::DriverKind::krauss;
  else if (name == "krauss1998")
    *kind = kernel::DriverKind::krauss1998;
  else if (name == "idm")
    *kind = kernel::DriverKind::idm;
  else if (name == "policy")
    *kind = kernel::DriverKind::policy;
  else
    return false;
  return true;
}

std::string format_double(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

bool parse_double(const std::string& text, double* value) {
  const auto result = std::from_chars(text.data(), text.data() + text.size(), *value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && std::isfinite(*value);
}

// "yes" or "no", as run_spec_fields writes a switch.
bool parse_yes_no(const std::string& text, bool* value) {
  if (text != "yes" && text != "no") return false;
  *value = text == "yes";
  return true;
}

template <class T>
bool parse_unsigned(const std::string& text, T* value) {
  const auto result = std::from_chars(text.data(), text.data() + text.size(), *value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

std::uint64_t hash_file(const std::string& path, bool* ok) {
  Expected<std::string> text = kernel::spec::read_text_file(path);
  *ok = text.ok();
  if (!text.ok()) return 0;
  kernel::CanonicalHasher hasher;
  hasher.add_bytes(text.value().data(), text.value().size());
  return hasher.digest();
}

}  // namespace

std::string input_hash_hex(const std::string& path) {
  bool ok = false;
  const std::uint64_t hash = hash_file(path, &ok);
  if (!ok) return "unreadable";
  char text[17];
  kernel::format_hash_hex(hash, text);
  return text;
}

const char* driver_names() { return "cityflow, krauss, krauss1998, idm, policy (with --model)"; }

Expected<PreparedRun> prepare_run(const RunSpec& spec) {
  PreparedRun run;
  Expected<kernel::spec::ScenarioSpec> scenario = kernel::spec::load_scenario(spec.scenario);
  if (!scenario.ok()) return scenario.error();
  run.scenario = kernel::scenario_realisation(std::move(scenario).value(), spec.realisation);
  kernel::ModelOptions options;
  if (!parse_driver(spec.driver, &options.driver)) {
    return Error{"--driver " + spec.driver + ": unknown driver; expected one of " + driver_names()};
  }
  if (spec.dynamics == "ideal") {
    options.dynamics = kernel::DynamicsMode::ideal;
  } else if (spec.dynamics == "lagged") {
    options.dynamics = kernel::DynamicsMode::lagged;
  } else {
    return Error{"--dynamics " + spec.dynamics + ": expected ideal or lagged"};
  }
  if (spec.cityflow_version == "current") {
    options.cityflow_version = kernel::CityflowVersion::current;
  } else if (spec.cityflow_version == "2019") {
    options.cityflow_version = kernel::CityflowVersion::v2019;
  } else {
    return Error{"--cityflow-version " + spec.cityflow_version +
                 ": expected current (CityFlow 81ee0f4) or 2019 (the build that made the paper's data)"};
  }
  const bool builtin = kernel::is_builtin_scenario(spec.scenario);
  if (spec.duration_s < 0.0) return Error{"duration_s: expected a positive number of seconds"};
  run.duration_s = spec.duration_s > 0.0 ? spec.duration_s : (builtin ? 300.0 : 3600.0);
  if (!(run.duration_s <= 1e7)) return Error{"--duration: expected a positive number of seconds up to 1e7"};
  options.duration_ms = std::llround(run.duration_s * 1000.0);
  run.cameras =
      !spec.cameras.empty() ? spec.cameras : (spec.scenario == "ring" ? "points:0,57.5,115,172.5" : "signals");
  Expected<kernel::CameraOptions> cameras = kernel::parse_camera_options(run.cameras);
  if (!cameras.ok()) return cameras.error();
  options.cameras = cameras.value();
  options.seed = spec.seed;
  options.substeps = spec.substeps;
  options.use_signal_plan = spec.signal_plan;
  options.policy_stop_lines = spec.policy_stop_lines;
  options.cityflow_cap = spec.cityflow_cap;
  options.policy_teacher_forced = spec.policy_teacher_forced;
  options.krauss_sigma = spec.krauss_sigma;
  options.idm_spread = spec.idm_spread;
  options.idm_accel_noise_mps2 = spec.idm_noise_mps2;
  options.max_vehicles = spec.max_vehicles;
  if (spec.krauss_sigma < 0.0 || spec.krauss_sigma > 1.0) return Error{"--krauss-sigma: expected 0 to 1"};
  if (spec.idm_spread < 0.0 || spec.idm_spread > 0.5) return Error{"--idm-spread: expected 0 to 0.5"};
  if (spec.idm_noise_mps2 < 0.0) return Error{"--idm-noise: expected a non-negative acceleration"};
  if (options.driver == kernel::DriverKind::policy) {
    if (spec.model.empty()) return Error{"--driver policy: expected --model with the policy's .imn file"};
    Expected<LoadedModelFile> file = load_model_file(spec.model);
    if (!file.ok()) return file.error();
    run.policy_file = std::move(file).value();
    if (Expected<void> fits = kernel::check_policy_network(run.policy_file.model); !fits.ok()) {
      return fits.error().within(spec.model);
    }
    run.policy = kernel::PolicyInput{run.policy_file.model, spec.policy_sample, spec.seed};
  }
  std::optional<KraussModelFile> krauss;
  if ((options.driver == kernel::DriverKind::krauss || options.driver == kernel::DriverKind::krauss1998) &&
      !spec.model.empty()) {
    Expected<KraussModelFile> file = read_krauss_model_file(spec.model);
    if (!file.ok()) return file.error();
    if (file.value().driver != spec.driver) {
      return Error{spec.model + ": driver: the parameters are for " + file.value().driver + ", not --driver " +
                   spec.driver};
    }
    krauss = file.value();
  }
  Expected<kernel::Model> model = kernel::build_model(run.scenario, options);
  if (!model.ok()) return model.error();
  run.model = std::move(model).value();
  if (krauss) run.model = learner::with_krauss_parameters(run.model, krauss->parameters);
  for (const std::string* path : {static_cast<const std::string*>(&run.scenario.roadnet_path),
                                  static_cast<const std::string*>(&run.scenario.flow_path),
                                  static_cast<const std::string*>(&run.scenario.signal_plan_path), &spec.model}) {
    if (path->empty()) continue;
    bool ok = false;
    const std::uint64_t hash = hash_file(*path, &ok);
    if (ok) run.input_hashes.emplace_back(*path, hash);
  }
  return run;
}

std::vector<std::pair<std::string, std::string>> run_spec_fields(const RunSpec& spec) {
  std::vector<std::pair<std::string, std::string>> fields = {
      {"scenario", spec.scenario},
      {"driver", spec.driver},
      {"seed", std::to_string(spec.seed)},
      {"realisation", std::to_string(spec.realisation)},
      {"duration_s", format_double(spec.duration_s)},
      {"cameras", spec.cameras.empty() ? "default" : spec.cameras},
      {"dynamics", spec.dynamics},
      {"cityflow_version", spec.cityflow_version},
      {"substeps", std::to_string(spec.substeps)},
      {"idm_spread", format_double(spec.idm_spread)},
      {"idm_noise_mps2", format_double(spec.idm_noise_mps2)},
      {"krauss_sigma", format_double(spec.krauss_sigma)},
      {"signal_plan", spec.signal_plan ? "yes" : "no"},
      {"policy_stop_lines", spec.policy_stop_lines ? "yes" : "no"},
      {"max_vehicles", std::to_string(spec.max_vehicles)},
      {"model", spec.model.empty() ? "none" : spec.model},
      {"policy_sample", spec.policy_sample ? "yes" : "no"}};
  // Written only when set, so that the records of runs without it keep their bytes.
  if (spec.cityflow_cap) fields.emplace_back("cityflow_cap", "yes");
  if (spec.policy_teacher_forced) fields.emplace_back("policy_teacher_forced", "yes");
  return fields;
}

bool set_run_spec_field(RunSpec& spec, const std::string& key, const std::string& value) {
  if (key == "scenario")
    spec.scenario = value;
  else if (key == "driver")
    spec.driver = value;
  else if (key == "seed")
    return parse_unsigned(value, &spec.seed);
  else if (key == "realisation")
    return parse_unsigned(value, &spec.realisation);
  else if (key == "duration_s")
    return parse_double(value, &spec.duration_s);
  else if (key == "cameras")
    spec.cameras = value == "default" ? "" : value;
  else if (key == "dynamics")
    spec.dynamics = value;
  else if (key == "cityflow_version")
    spec.cityflow_version = value;
  else if (key == "substeps")
    return parse_unsigned(value, &spec.substeps);
  else if (key == "idm_spread")
    return parse_double(value, &spec.idm_spread);
  else if (key == "idm_noise_mps2")
    return parse_double(value, &spec.idm_noise_mps2);
  else if (key == "krauss_sigma")
    return parse_double(value, &spec.krauss_sigma);
  else if (key == "policy_stop_lines")
    return parse_yes_no(value, &spec.policy_stop_lines);
  else if (key == "cityflow_cap")
    return parse_yes_no(value, &spec.cityflow_cap);
  else if (key == "policy_teacher_forced")
    return parse_yes_no(value, &spec.policy_teacher_forced);
  else if (key == "signal_plan")
    return parse_yes_no(value, &spec.signal_plan);
  else if (key == "max_vehicles")
    return parse_unsigned(value, &spec.max_vehicles);
  else if (key == "model")
    spec.model = value == "none" ? "" : value;
  else if (key == "policy_sample")
    return parse_yes_no(value, &spec.policy_sample);
  else
    return false;
  return true;
}

}  // namespace imin_app
