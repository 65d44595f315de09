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

// A vehicle standing on the network when the run starts (the built-in ring has no flows, only these).
struct PlacedVehicleSpec {
  VehicleTypeSpec vehicle;
  std::vector<std::uint32_t> route_roads;  // full road sequence (indices into NetworkSpec::roads)
  bool route_loops = false;                // drive the route again and again (a ring road)
  std::uint32_t lane = 0;                  // lane index on the first road
  double position_m = 0.0;                 // front bumper, metres from the lane start
  double speed_mps = 0.0;
};

// A scenario as its files describe it; the paths are the ones actually read, for messages and run.log.
struct ScenarioSpec {
  std::int64_t interval_ms = 1000;   // the control interval (CityFlow `interval`)
  std::uint64_t seed = 0;            // CityFlow `seed`
  bool external_signal_control = false;  // CityFlow `rlTrafficLight`: lights advance only when told to
  NetworkSpec network;
  std::vector<FlowSpec> flows;
  std::optional<SignalPlanSpec> signal_plan;  // the paper's `signalPlanFile`, when given
  std::vector<PlacedVehicleSpec> placed_vehicles;
  std::string name;  // what the user called it: a built-in name, a dataset name or the config path
  std::string roadnet_path;
  std::string flow_path;
  std::string signal_plan_path;  // empty without a plan
};

}  // namespace kernel::spec
