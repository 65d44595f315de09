// ScenarioSpec: everything a CityFlow config.json names, loaded and checked: the network, the flows, the step
// interval and, with the paper's extension, a recorded signal plan.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/spec/flow_spec.hpp"
#include "kernel/spec/network_spec.hpp"
#include "kernel/spec/signal_plan_spec.hpp"

namespace kernel::spec {

// A scenario as its files describe it; the paths are the ones actually read, for messages and run.log.
struct ScenarioSpec {
  std::int64_t interval_ms = 1000;   // the control interval (CityFlow `interval`)
  std::uint64_t seed = 0;            // CityFlow `seed`
  bool external_signal_control = false;  // CityFlow `rlTrafficLight`: lights advance only when told to
  NetworkSpec network;
  std::vector<FlowSpec> flows;
  std::optional<SignalPlanSpec> signal_plan;  // the paper's `signalPlanFile`, when given
  std::string roadnet_path;
  std::string flow_path;
  std::string signal_plan_path;  // empty without a plan
};

}  // namespace kernel::spec
