#include "krauss_model_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app {

bool is_krauss_model_file(const std::string& path) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return false;
  const std::size_t first = text.value().find_first_not_of(" \t\r\n");
  return first != std::string::npos && text.value()[first] == '{';
}

kernel::Expected<KraussModelFile> read_krauss_model_file(const std::string& path) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return text.error();
  const nlohmann::json j = nlohmann::json::parse(text.value(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return kernel::Error{path + ": not a JSON object"};
  if (j.value("format", "") != "imin-krauss-parameters") {
    return kernel::Error{path + ": format: expected \"imin-krauss-parameters\""};
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1) {
    return kernel::Error{path + ": version: expected 1"};
  }
  KraussModelFile file;
  file.driver = j.value("driver", "");
  if (file.driver != "krauss" && file.driver != "krauss1998") {
    return kernel::Error{path + ": driver: expected \"krauss\" or \"krauss1998\""};
  }
  for (const auto& [key, target] : {std::pair<const char*, double*>{"max_speed_mps", &file.parameters.max_speed_mps},
                                    {"max_accel_mps2", &file.parameters.max_accel_mps2},
                                    {"max_decel_mps2", &file.parameters.max_decel_mps2}}) {
    if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()) || j[key].get<double>() <= 0.0) {
      return kernel::Error{path + ": " + key + ": expected a positive number"};
    }
    *target = j[key].get<double>();
  }
  file.loss = j.value("loss", 0.0);
  return file;
}

std::string krauss_model_text(const KraussModelFile& file) {
  const nlohmann::json j = {{"format", "imin-krauss-parameters"},
                            {"version", 1},
                            {"driver", file.driver},
                            {"max_speed_mps", file.parameters.max_speed_mps},
                            {"max_accel_mps2", file.parameters.max_accel_mps2},
                            {"max_decel_mps2", file.parameters.max_decel_mps2},
                            {"loss", file.loss}};
  return j.dump(2) + "\n";
}

}  // namespace imin_app
