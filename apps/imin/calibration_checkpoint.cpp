#include "calibration_checkpoint.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app {

std::string calibration_checkpoint_text(const CalibrationCheckpoint& c) {
  nlohmann::json evaluated = nlohmann::json::array();
  for (const learner::CalibrationStep& s : c.evaluated) {
    evaluated.push_back({s.parameters.max_speed_mps, s.parameters.max_accel_mps2, s.parameters.max_decel_mps2, s.loss});
  }
  const nlohmann::json j = {{"format", "imin-calibration-checkpoint"},
                            {"version", 1},
                            {"method", c.method},
                            {"seed", c.seed},
                            {"evaluated", evaluated}};
  return j.dump() + "\n";
}

kernel::Expected<CalibrationCheckpoint> read_calibration_checkpoint(const std::string& path) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return text.error();
  return parse_calibration_checkpoint(text.value(), path);
}

kernel::Expected<CalibrationCheckpoint> parse_calibration_checkpoint(const std::string& text, const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return kernel::Error{path + ": not a JSON object"};
  if (!j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != "imin-calibration-checkpoint") {
    return kernel::Error{path + ": format: expected \"imin-calibration-checkpoint\""};
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1) {
    return kernel::Error{path + ": version: expected 1"};
  }
  CalibrationCheckpoint c;
  if (!j.contains("method") || !j["method"].is_string()) return kernel::Error{path + ": method: expected a string"};
  c.method = j["method"].get<std::string>();
  if (!j.contains("seed") || !j["seed"].is_number_unsigned()) {
    return kernel::Error{path + ": seed: expected a non-negative integer"};
  }
  c.seed = j["seed"].get<std::uint64_t>();
  if (!j.contains("evaluated") || !j["evaluated"].is_array()) {
    return kernel::Error{path + ": evaluated: expected an array"};
  }
  for (std::size_t k = 0; k < j["evaluated"].size(); ++k) {
    const nlohmann::json& e = j["evaluated"][k];
    const std::string where = path + ": evaluated[" + std::to_string(k) + "]: ";
    if (!e.is_array() || e.size() != 4) return kernel::Error{where + "expected [max_speed_mps, max_accel_mps2, max_decel_mps2, loss]"};
    double v[4];
    for (int i = 0; i < 4; ++i) {
      if (!e[i].is_number() || !std::isfinite(e[i].get<double>())) return kernel::Error{where + "expected 4 finite numbers"};
      v[i] = e[i].get<double>();
    }
    c.evaluated.push_back({{v[0], v[1], v[2]}, v[3]});
  }
  return c;
}

}  // namespace imin_app
