#include "kernel/spec/scenario_catalog.hpp"

#include <cstdlib>

#include "kernel/scenarios/builtin_scenarios.hpp"
#include "kernel/spec/cityflow_scenario.hpp"

namespace kernel::spec {
namespace {

struct Bundled {
  const char* name;
  const char* folder;
  bool has_plan;
};

constexpr Bundled kBundled[] = {
    {"hangzhou_4x4", "imingail_paper/hangzhou_4x4", true},
    {"la_1x4", "imingail_paper/la_1x4", true},
    {"hangzhou_1x1", "imingail_paper/hangzhou_1x1_kn_hz", true},
    {"cityflow_example", "cityflow_example_1x1", false},
};

}  // namespace

const std::vector<std::string>& bundled_dataset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const Bundled& b : kBundled) list.emplace_back(b.name);
    return list;
  }();
  return names;
}

std::string data_directory() {
  if (const char* override_dir = std::getenv("IMIN_DATA_DIR"); override_dir != nullptr && *override_dir != '\0') {
    return override_dir;
  }
  return IMIN_SOURCE_DATA_DIR;
}

Expected<ScenarioSpec> load_scenario(const std::string& name) {
  if (is_builtin_scenario(name)) return builtin_scenario(name);
  for (const Bundled& b : kBundled) {
    if (name != b.name) continue;
    const std::string folder = data_directory() + "/" + b.folder + "/";
    return load_cityflow_files(name, folder + "roadnet.json", folder + "flow.json",
                               b.has_plan ? folder + "signal_plan.txt" : "");
  }
  if (name.size() >= 5 && name.substr(name.size() - 5) == ".json") return load_cityflow_scenario(name);
  std::string known = "ring, ring:N, intersection, grid:RxC";
  for (const Bundled& b : kBundled) known += std::string(", ") + b.name;
  return Error{"--scenario " + name + ": unknown scenario; expected one of " + known +
                   " or the path of a CityFlow config.json"};
}

}  // namespace kernel::spec
