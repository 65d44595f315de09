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

// The full road sequence through `anchors` (road indices): each consecutive pair joined by the shortest path,
// ties broken towards lower road indices so the result never depends on container order. Returns the index k
// of the first anchor that cannot be reached from anchor k - 1 in `unreachable_anchor` and nullopt when the
// anchors do not connect.
std::optional<std::vector<std::uint32_t>> plan_route(const NetworkSpec& network,
                                                     const std::vector<std::uint32_t>& anchors,
                                                     std::size_t* unreachable_anchor);

}  // namespace kernel::spec
