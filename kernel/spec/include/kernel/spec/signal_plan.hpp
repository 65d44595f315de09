// Loader of the paper's signal-plan file (`signalPlanFile`): tab-separated, a header of intersection ids, then
// one row of phase indices per second.
#pragma once

#include <string_view>

#include "kernel/spec/network_spec.hpp"
#include "kernel/spec/signal_plan_spec.hpp"
#include "kernel/expected.hpp"

namespace kernel::spec {

// Parses the signal plan `text` against `network`; `file` names it in messages. Refuses, naming the row and
// column (both 1-based, the header being row 1), an unknown, virtual or repeated intersection id, a row with the
// wrong number of cells, an empty or non-integer cell, and a phase index the intersection does not have.
Expected<SignalPlanSpec> load_signal_plan(std::string_view text, std::string_view file, const NetworkSpec& network);

}  // namespace kernel::spec
