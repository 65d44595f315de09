// Loader of a whole CityFlow scenario from its config.json: the config's own fields, then the roadnet, the flows
// and (the paper's extension key `signalPlanFile`) the signal plan it names.
#pragma once

#include <string>
#include <string_view>

#include "kernel/spec/scenario_spec.hpp"
#include "kernel/expected.hpp"

namespace kernel::spec {

// Reads the text of the file at `path`; the error names the path and the reason ("no such file", ...).
Expected<std::string> read_text_file(const std::string& path);

// Loads the scenario of the CityFlow config at `config_path`. File names are `dir` + name, as in CityFlow; a
// relative result is looked up first from the working directory (CityFlow's rule) and then from the config's own
// folder, and an error names both places. `laneChange: true` is refused: imin has no lane-change model.
Expected<ScenarioSpec> load_cityflow_scenario(const std::string& config_path);

// The same from the config's text, as if read from `config_path` (whose folder the file names are relative to).
Expected<ScenarioSpec> parse_cityflow_scenario(std::string_view text, const std::string& config_path);

// Loads a scenario from its roadnet and flow files (and a signal plan unless the path is empty) with CityFlow's
// defaults for the rest: interval 1 s, seed 0, fixed-time signals. `name` is how messages refer to it.
Expected<ScenarioSpec> load_cityflow_files(const std::string& name, const std::string& roadnet_path,
                                         const std::string& flow_path, const std::string& signal_plan_path);

}  // namespace kernel::spec
