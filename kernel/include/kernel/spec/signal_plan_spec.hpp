// SignalPlanSpec: the paper's signal-plan extension to CityFlow, a phase index per signalised intersection for
// every second of the simulation (it replaces the roadnet's fixed phase times).
#pragma once

#include <cstdint>
#include <vector>

namespace kernel::spec {

// A recorded signal plan: phase_by_second[s][k] is the phase index of intersections[k] during second s.
struct SignalPlanSpec {
  std::vector<std::uint32_t> intersections;                 // indices into NetworkSpec::intersections
  std::vector<std::vector<std::uint32_t>> phase_by_second;  // one row per second, one column per intersection
};

}  // namespace kernel::spec
