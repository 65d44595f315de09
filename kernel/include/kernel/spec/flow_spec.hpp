// FlowSpec: the vehicles a scenario spawns, as described by CityFlow's flow.json, checked against the network.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kernel::spec {

// A vehicle type: CityFlow's nine vehicle fields, in SI units (m, m/s, m/s^2, s).
struct VehicleTypeSpec {
  double length_m = 5.0;
  double width_m = 2.0;
  double max_accel_mps2 = 2.0;
  double max_decel_mps2 = 4.5;
  double usual_accel_mps2 = 2.0;
  double usual_decel_mps2 = 4.5;
  double min_gap_m = 2.5;
  double max_speed_mps = 16.67;
  double headway_s = 1.5;

  friend bool operator==(const VehicleTypeSpec&, const VehicleTypeSpec&) = default;
};

// A flow: vehicles of one type along one route, the first at start_ms, then one every interval_ms while the
// spawn time is <= end_ms (end_ms < 0: until the end of the simulation).
struct FlowSpec {
  VehicleTypeSpec vehicle;
  std::vector<std::uint32_t> route_anchors;  // indices into NetworkSpec::roads, as the file lists them
  std::vector<std::uint32_t> route_roads;    // the full road sequence: anchors joined by shortest linked paths
  std::int64_t interval_ms = 1000;
  std::int64_t start_ms = 0;
  std::int64_t end_ms = -1;
};

}  // namespace kernel::spec
