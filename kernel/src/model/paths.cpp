// The lane paths of routes: the lanes and links a vehicle drives from its first lane, choosing the next lane by
// CityFlow's rule of the Model's version (cityflow_rules.hpp).
#include "model/builder.hpp"

#include <algorithm>
#include <cstdlib>

namespace kernel::model_build {

namespace {

// CityFlow's lane choice: among candidate links, the one whose end lane index is closest to the current lane's
// index, the first such on ties.
std::uint32_t closest_link(const Model& model, std::uint32_t lane, const std::vector<std::uint32_t>& links) {
  std::uint32_t best = kNone;
  int best_diff = 0;
  for (const std::uint32_t link : links) {
    const int diff = std::abs(static_cast<int>(model.drivables[model.drivables[link].end_lane].lane_index) -
                              static_cast<int>(model.drivables[lane].lane_index));
    if (best == kNone || diff < best_diff) {
      best = link;
      best_diff = diff;
    }
  }
  return best;
}

}  // namespace

bool lane_leads_to(const Model& model, std::uint32_t lane, std::uint32_t road) {
  const Drivable& d = model.drivables[lane];
  for (std::uint32_t j = 0; j < d.out_link_count; ++j) {
    if (model.drivables[model.drivables[model.out_links[d.first_out_link + j]].end_lane].road == road) return true;
  }
  return false;
}

// The 2019 build's next lane (reference/paper-cityflow-notes.md, rule 4): the link whose end lane sits at the
// same relative place across the road, |lanes_next * index_here - lanes_here * index_next| smallest, the first in
// roadnet order on a tie.
namespace {

std::uint32_t proportional_link(const Model& model, const spec::NetworkSpec& network, std::uint32_t lane,
                                const std::vector<std::uint32_t>& links) {
  std::uint32_t best = kNone;
  std::int64_t best_diff = 0;
  const Drivable& here = model.drivables[lane];
  const auto lanes_here = static_cast<std::int64_t>(network.roads[here.road].lanes.size());
  for (const std::uint32_t link : links) {
    const Drivable& next = model.drivables[model.drivables[link].end_lane];
    const auto lanes_next = static_cast<std::int64_t>(network.roads[next.road].lanes.size());
    const std::int64_t diff = std::abs(lanes_next * static_cast<std::int64_t>(here.lane_index) -
                                       lanes_here * static_cast<std::int64_t>(next.lane_index));
    if (best == kNone || diff < best_diff) {
      best = link;
      best_diff = diff;
    }
  }
  return best;
}

}  // namespace

std::optional<std::uint32_t> Builder::plan_path(const std::vector<std::uint32_t>& roads, std::uint32_t first_lane,
                                                bool loops) {
  const auto key = std::make_pair(roads, std::make_pair(first_lane, loops));
  if (const auto found = path_cache_.find(key); found != path_cache_.end()) return found->second;
  const auto links_to_road = [&](std::uint32_t lane, std::uint32_t road) {
    std::vector<std::uint32_t> links;
    const Drivable& d = model_.drivables[lane];
    for (std::uint32_t k = 0; k < d.out_link_count; ++k) {
      const std::uint32_t link = model_.out_links[d.first_out_link + k];
      if (model_.drivables[model_.drivables[link].end_lane].road == road) links.push_back(link);
    }
    return links;
  };
  Path path;
  path.first = static_cast<std::uint32_t>(model_.path_drivables.size());
  path.loops = loops;
  std::vector<std::uint32_t> drivables{first_lane};
  std::uint32_t lane = first_lane;
  for (std::size_t r = 0; r + 1 < roads.size(); ++r) {
    std::vector<std::uint32_t> links = links_to_road(lane, roads[r + 1]);
    if (r + 2 < roads.size()) {
      std::erase_if(links, [&](std::uint32_t link) {
        return links_to_road(model_.drivables[link].end_lane, roads[r + 2]).empty();
      });
    }
    if (links.empty()) return std::nullopt;
    const std::uint32_t link = model_.rules.paths.proportional_next_lane
                                   ? proportional_link(model_, network_, lane, links)
                                   : closest_link(model_, lane, links);
    lane = model_.drivables[link].end_lane;
    drivables.push_back(link);
    drivables.push_back(lane);
  }
  double start = 0.0;
  for (const std::uint32_t d : drivables) {
    model_.path_drivables.push_back(d);
    model_.path_start_m.push_back(start);
    start += model_.drivables[d].length_m;
  }
  path.count = static_cast<std::uint32_t>(drivables.size());
  const auto index = static_cast<std::uint32_t>(model_.paths.size());
  model_.paths.push_back(path);
  path_cache_.emplace(key, index);
  return index;
}

}  // namespace kernel::model_build
