// Capacity: placed vehicles fit their lanes, and how many vehicles the network can hold at once (the State's size).
#include "model/builder.hpp"

#include <algorithm>

namespace kernel::model_build {

std::optional<Error> Builder::check_capacity() {
  // Placed vehicles must fit on their lanes one behind the other with their minimum gaps.
  std::vector<double> needed(model_.drivables.size(), 0.0);
  std::vector<std::uint32_t> count(model_.drivables.size(), 0);
  for (const Spawn& spawn : model_.spawns) {
    if (!spawn.placed) continue;
    const std::uint32_t lane = model_.path_drivables[model_.paths[spawn.path].first];
    const VehicleType& type = model_.vehicle_types[spawn.type];
    needed[lane] += type.length_m + type.min_gap_m;
    ++count[lane];
  }
  for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
    if (count[lane] == 0 || needed[lane] <= model_.drivables[lane].length_m) continue;
    const double per_vehicle = needed[lane] / count[lane];
    return Error{"scenario " + scenario_.name + ": " + std::to_string(count[lane]) + " vehicles on lane " +
                 model_.drivables[lane].id + " need " + fmt(needed[lane]) + " m; expected at most " +
                 std::to_string(static_cast<long>(model_.drivables[lane].length_m / per_vehicle)) +
                 " vehicles, the capacity of its " + fmt(model_.drivables[lane].length_m) + " m"};
  }
  // Running vehicles never overlap, so each drivable holds at most length / shortest vehicle + 1 of them.
  double shortest = 0.0;
  for (const VehicleType& type : model_.vehicle_types) {
    if (shortest == 0.0 || type.length_m < shortest) shortest = type.length_m;
  }
  std::uint64_t network_capacity = 0;
  for (const Drivable& d : model_.drivables) {
    network_capacity += static_cast<std::uint64_t>(d.length_m / std::max(shortest, 0.1)) + 1;
  }
  model_.max_running = static_cast<std::uint32_t>(std::min<std::uint64_t>(network_capacity, model_.spawns.size()));
  return std::nullopt;
}

}  // namespace kernel::model_build
