// Route planning on a NetworkSpec, as CityFlow does it: consecutive route anchors are joined by the shortest
// path over roads that a road link connects, weighted by each road's driving length.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "kernel/spec/network_spec.hpp"

namespace kernel::spec {

// Driving length of `road` in metres: its polyline length minus the width of each non-virtual end intersection
// (CityFlow shortens lanes by that much). May be negative for a malformed network; the caller decides.
double road_driving_length_m(const NetworkSpec& network, std::uint32_t road);

// Plans routes on one network; built once (it derives which road follows which), then asked for many routes.
class RoutePlanner {
 public:
  // Derives the road-to-road successor lists of `network`, which must outlive the planner.
  explicit RoutePlanner(const NetworkSpec& network);

  // The full road sequence through `anchors` (road indices): each consecutive pair joined by the shortest path,
  // ties broken towards lower road indices so the result never depends on container order. When the anchors do
  // not connect, returns nullopt and stores in `unreachable_anchor` the index k of the first anchor that cannot be
  // reached from anchor k - 1.
  std::optional<std::vector<std::uint32_t>> plan(const std::vector<std::uint32_t>& anchors,
                                                 std::size_t* unreachable_anchor) const;

 private:
  std::optional<std::vector<std::uint32_t>> shortest_path(std::uint32_t from, std::uint32_t to) const;

  const NetworkSpec& network_;
  std::vector<std::vector<std::uint32_t>> successors_;  // successors_[r]: roads one road link away, sorted
  std::vector<double> driving_length_m_;                 // per road, clamped at 0 for use as a path cost
};

}  // namespace kernel::spec
