// IdIndex: the one way the loaders turn a road or intersection id from a file into its index in a NetworkSpec.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "kernel/spec/network_spec.hpp"

namespace kernel::spec {

class IdIndex {
 public:
  // Records that `id` has index `index`; returns false (and changes nothing) if `id` is already recorded.
  bool add(const std::string& id, std::uint32_t index) { return ids_.emplace(id, index).second; }
  // The index recorded for `id`, if any.
  std::optional<std::uint32_t> find(std::string_view id) const {
    const auto found = ids_.find(id);
    if (found == ids_.end()) return std::nullopt;
    return found->second;
  }

 private:
  std::map<std::string, std::uint32_t, std::less<>> ids_;
};

// Indexes the ids of every road of `network` (ids are unique in a loaded network).
inline IdIndex index_road_ids(const NetworkSpec& network) {
  IdIndex index;
  for (std::uint32_t road = 0; road < network.roads.size(); ++road) index.add(network.roads[road].id, road);
  return index;
}

// Indexes the ids of every intersection of `network`.
inline IdIndex index_intersection_ids(const NetworkSpec& network) {
  IdIndex index;
  for (std::uint32_t k = 0; k < network.intersections.size(); ++k) index.add(network.intersections[k].id, k);
  return index;
}

}  // namespace kernel::spec
