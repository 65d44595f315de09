#include "kernel/scenarios/scenario_realisation.hpp"

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"

namespace kernel {

spec::ScenarioSpec scenario_realisation(spec::ScenarioSpec scenario, std::uint32_t k) {
  if (k == 0) return scenario;
  random::RandomStream phases(k, kRealisationPhases);
  std::vector<spec::FlowSpec> flows;
  flows.reserve(scenario.flows.size());
  for (spec::FlowSpec& flow : scenario.flows) {
    const bool single = flow.end_ms >= 0 && flow.end_ms - flow.start_ms < flow.interval_ms;
    if (single) {
      const std::int64_t shift = kRealisationShiftMs * static_cast<std::int64_t>(k);
      if (flow.start_ms < shift) continue;
      flow.start_ms -= shift;
      flow.end_ms -= shift;
    } else {
      const auto phase = static_cast<std::int64_t>(random::uniform01(phases) * static_cast<double>(flow.interval_ms));
      flow.start_ms += phase;
      if (flow.end_ms >= 0) flow.end_ms += phase;
    }
    flows.push_back(std::move(flow));
  }
  scenario.flows = std::move(flows);
  return scenario;
}

}  // namespace kernel
