// The scenario names `--scenario` accepts: a built-in generator (ring, intersection, grid:RxC), a dataset bundled
// in data/ (hangzhou_4x4, la_1x4, hangzhou_1x1, cityflow_example) or the path of a CityFlow config.json.
#pragma once

#include <string>
#include <vector>

#include "kernel/spec/scenario_spec.hpp"
#include "kernel/expected.hpp"

namespace kernel::spec {

// The bundled dataset names, in the order help texts list them.
const std::vector<std::string>& bundled_dataset_names();

// The folder holding the bundled datasets: $IMIN_DATA_DIR when set, else the source tree's data/.
std::string data_directory();

// Loads scenario `name`. Bundled datasets come with the paper's signal plan where they have one (the builder can
// ignore it); a name that is none of the three kinds is refused with the list of what is accepted.
Expected<ScenarioSpec> load_scenario(const std::string& name);

}  // namespace kernel::spec
