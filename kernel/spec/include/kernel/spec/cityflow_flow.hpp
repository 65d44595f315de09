// Loader of CityFlow's flow.json: a JSON array of flows, each with its vehicle type, route anchors and timing.
#pragma once

#include <string_view>
#include <vector>

#include "kernel/spec/flow_spec.hpp"
#include "kernel/spec/network_spec.hpp"
#include "kernel/expected.hpp"

namespace kernel::spec {

// Parses and checks the flow JSON `text` against `network`; `file` names it in messages. All nine vehicle fields
// are required (as in CityFlow); lengths, speeds, accelerations and interval must be > 0, minGap and headwayTime
// >= 0; every route road must exist and be reachable from the one before (the full route is planned here);
// times are whole seconds (CityFlow reads them as integers).
Expected<std::vector<FlowSpec>> load_cityflow_flow(std::string_view text, std::string_view file,
                                                 const NetworkSpec& network);

}  // namespace kernel::spec
