// Route planning: Dijkstra over roads, with successor lists built from the intersections' road links.
#include "kernel/spec/route_planner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

namespace kernel::spec {

double road_driving_length_m(const NetworkSpec& network, std::uint32_t road) {
  const RoadSpec& spec = network.roads[road];
  double length = 0.0;
  for (std::size_t k = 1; k < spec.points.size(); ++k) {
    // CityFlow's Point::len(), sqrt(x x + y y): hypot is not correctly rounded, so its bits differ by machine.
    const double dx = spec.points[k].x - spec.points[k - 1].x;
    const double dy = spec.points[k].y - spec.points[k - 1].y;
    length += std::sqrt(dx * dx + dy * dy);
  }
  for (std::uint32_t end : {spec.start_intersection, spec.end_intersection}) {
    const IntersectionSpec& intersection = network.intersections[end];
    if (!intersection.is_virtual) length -= intersection.width_m;
  }
  return length;
}

RoutePlanner::RoutePlanner(const NetworkSpec& network)
    : network_(network), successors_(network.roads.size()), driving_length_m_(network.roads.size()) {
  for (const IntersectionSpec& intersection : network.intersections) {
    for (const RoadLinkSpec& link : intersection.road_links) successors_[link.start_road].push_back(link.end_road);
  }
  for (auto& list : successors_) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  for (std::uint32_t road = 0; road < network.roads.size(); ++road) {
    driving_length_m_[road] = std::max(0.0, road_driving_length_m(network, road));
  }
}

// Shortest path from road `from` to road `to` (both included), cost = driving length of every road after `from`.
std::optional<std::vector<std::uint32_t>> RoutePlanner::shortest_path(std::uint32_t from, std::uint32_t to) const {
  if (from == to) return std::vector<std::uint32_t>{from};
  const std::size_t count = network_.roads.size();
  std::vector<double> cost(count, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> previous(count, static_cast<std::uint32_t>(count));
  // (cost, road) pairs: equal costs pop the lower road index first, which makes ties deterministic.
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  cost[from] = 0.0;
  frontier.emplace(0.0, from);
  while (!frontier.empty()) {
    const auto [here_cost, here] = frontier.top();
    frontier.pop();
    if (here_cost > cost[here]) continue;
    if (here == to) break;
    for (std::uint32_t next : successors_[here]) {
      const double next_cost = here_cost + driving_length_m_[next];
      if (next_cost < cost[next]) {
        cost[next] = next_cost;
        previous[next] = here;
        frontier.emplace(next_cost, next);
      }
    }
  }
  if (previous[to] == count) return std::nullopt;
  std::vector<std::uint32_t> path;
  for (std::uint32_t road = to; road != from; road = previous[road]) path.push_back(road);
  path.push_back(from);
  return std::vector<std::uint32_t>(path.rbegin(), path.rend());
}

std::optional<std::vector<std::uint32_t>> RoutePlanner::plan(const std::vector<std::uint32_t>& anchors,
                                                             std::size_t* unreachable_anchor) const {
  std::vector<std::uint32_t> route;
  if (anchors.empty()) return route;
  route.push_back(anchors.front());
  for (std::size_t k = 1; k < anchors.size(); ++k) {
    const auto leg = shortest_path(anchors[k - 1], anchors[k]);
    if (!leg) {
      if (unreachable_anchor != nullptr) *unreachable_anchor = k;
      return std::nullopt;
    }
    route.insert(route.end(), leg->begin() + 1, leg->end());
  }
  return route;
}

}  // namespace kernel::spec
