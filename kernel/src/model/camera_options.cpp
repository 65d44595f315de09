// The camera presets of --cameras as text: none, signals, points:A,B,... (metres) or rate:p.
#include <cmath>
#include <cstdlib>

#include "kernel/model_builder.hpp"

namespace kernel {

Expected<CameraOptions> parse_camera_options(const std::string& text) {
  CameraOptions options;
  const auto refuse = [&] {
    return Error{"--cameras " + text + ": expected none, signals, points:A,B,... (metres) or rate:p (0 < p <= 1)"};
  };
  if (text == "none" || text.empty()) return options;
  if (text == "signals") {
    options.kind = CameraOptions::Kind::signals;
    return options;
  }
  const auto parse_number = [](const std::string& item, double* value) {
    if (item.empty()) return false;
    char* end = nullptr;
    *value = std::strtod(item.c_str(), &end);
    return end == item.c_str() + item.size() && std::isfinite(*value);
  };
  if (text.rfind("points:", 0) == 0) {
    options.kind = CameraOptions::Kind::points;
    std::string rest = text.substr(7);
    std::size_t start = 0;
    while (start <= rest.size()) {
      const std::size_t comma = rest.find(',', start);
      const std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      double at = 0.0;
      if (!parse_number(item, &at) || at < 0.0) return refuse();
      options.points_m.push_back(at);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return options;
  }
  if (text.rfind("rate:", 0) == 0) {
    options.kind = CameraOptions::Kind::rate;
    if (!parse_number(text.substr(5), &options.keep_probability) || options.keep_probability <= 0.0 ||
        options.keep_probability > 1.0) {
      return refuse();
    }
    return options;
  }
  return refuse();
}

}  // namespace kernel
