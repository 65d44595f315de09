#include "formats/krauss_model_file.hpp"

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
  return parse_krauss_model_file(text.value(), path);
}

kernel::Expected<KraussModelFile> parse_krauss_model_file(const std::string& text, const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return kernel::Error{path + ": not a JSON object"};
  const auto is_text = [&j](const char* key, const char* wanted) {
    return j.contains(key) && j[key].is_string() && (wanted == nullptr || j[key].get<std::string>() == wanted);
  };
  if (!is_text("format", "imin-krauss-parameters")) {
    return kernel::Error{path + ": format: expected \"imin-krauss-parameters\""};
  }
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1) {
    return kernel::Error{path + ": version: expected 1"};
  }
  KraussModelFile file;
  if (is_text("driver", nullptr)) file.driver = j["driver"].get<std::string>();
  if (!is_text("driver", nullptr) || (file.driver != "krauss" && file.driver != "krauss1998")) {
    return kernel::Error{path + ": driver: expected \"krauss\" or \"krauss1998\""};
  }
  for (const auto& [key, target] : {std::pair<const char*, double*>{"max_speed_mps", &file.parameters.max_speed_mps},
                                    {"max_accel_mps2", &file.parameters.max_accel_mps2},
                                    {"max_decel_mps2", &file.parameters.max_decel_mps2}}) {
    if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()) ||
        j[key].get<double>() <= 0.0) {
      return kernel::Error{path + ": " + key + ": expected a positive number"};
    }
    *target = j[key].get<double>();
  }
  if (j.contains("loss")) {
    if (!j["loss"].is_number() || !std::isfinite(j["loss"].get<double>())) {
      return kernel::Error{path + ": loss: expected a finite number"};
    }
    file.loss = j["loss"].get<double>();
  }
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
