// Loader of CityFlow's roadnet.json (both the current form and the older one whose intersections omit `roads`).
#pragma once

#include <string_view>

#include "kernel/spec/network_spec.hpp"
#include "kernel/expected.hpp"

namespace kernel::spec {

// Parses and checks the roadnet JSON `text`; `file` names it in messages. Refuses, with the JSON path, any
// missing or ill-typed field, a non-finite or out-of-range number, a duplicate or unknown intersection or road id,
// a road link whose roads do not meet at its intersection, a lane link to a lane the road does not have, and a
// phase that names a missing road link.
Expected<NetworkSpec> load_cityflow_roadnet(std::string_view text, std::string_view file);

}  // namespace kernel::spec
