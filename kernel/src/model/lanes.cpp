// Lanes from the roads, lane links through the intersections with their curves, and the conflict points where
// two links of one intersection cross.
#include "model/builder.hpp"

#include <algorithm>

namespace kernel::model_build {

std::optional<Error> Builder::build_lanes() {
  model_.road_ids.reserve(network_.roads.size());
  for (std::uint32_t r = 0; r < network_.roads.size(); ++r) {
    const spec::RoadSpec& road = network_.roads[r];
    model_.road_ids.push_back(road.id);
    road_first_lane_.push_back(static_cast<std::uint32_t>(model_.drivables.size()));
    const spec::IntersectionSpec& start = network_.intersections[road.start_intersection];
    const spec::IntersectionSpec& end = network_.intersections[road.end_intersection];
    const double trim_start = start.is_virtual ? 0.0 : start.width_m;
    const double trim_end = end.is_virtual ? 0.0 : end.width_m;
    std::vector<double> widths;
    for (const spec::LaneSpec& lane : road.lanes) widths.push_back(lane.width_m);
    const std::vector<Polyline> untrimmed = model::lane_centre_lines(road.points, widths, 0.0, 0.0);
    const double road_length = model::polyline_length_m(road.points);
    if (road_length - trim_start - trim_end <= 0.0) {
      return Error{roadnet_name(scenario_) + ": roads[" + std::to_string(r) + "] (" + road.id + "): lane length " +
                   fmt(road_length - trim_start - trim_end) + " m after the widths of " + start.id + " and " + end.id +
                   "; expected a positive length"};
    }
    const std::vector<Polyline> trimmed = model::lane_centre_lines(road.points, widths, trim_start, trim_end);
    for (std::uint32_t k = 0; k < road.lanes.size(); ++k) {
      Drivable lane;
      lane.id = road.id + "_" + std::to_string(k);
      lane.kind = DrivableKind::lane;
      lane.length_m = model::polyline_length_m(trimmed[k]);
      lane.max_speed_mps = road.lanes[k].max_speed_mps;
      lane.road = r;
      lane.lane_index = k;
      model_.drivables.push_back(std::move(lane));
      drivable_points_.push_back(trimmed[k]);
      untrimmed_lane_points_.push_back(untrimmed[k]);
    }
  }
  model_.lane_count = static_cast<std::uint32_t>(model_.drivables.size());
  lane_out_links_.assign(model_.lane_count, {});
  return std::nullopt;
}

void Builder::build_links() {
  constexpr double kLinkMaxSpeed = 10000.0;  // CityFlow: lane links have no speed limit
  intersection_links_.assign(network_.intersections.size(), {});
  for (std::uint32_t i = 0; i < network_.intersections.size(); ++i) {
    const spec::IntersectionSpec& node = network_.intersections[i];
    for (std::uint32_t rl = 0; rl < node.road_links.size(); ++rl) {
      const spec::RoadLinkSpec& road_link = node.road_links[rl];
      for (const spec::LaneLinkSpec& lane_link : road_link.lane_links) {
        const std::uint32_t from = lane_drivable(road_link.start_road, lane_link.start_lane);
        const std::uint32_t to = lane_drivable(road_link.end_road, lane_link.end_lane);
        Polyline points = lane_link.points;
        if (points.empty()) {
          const Polyline& in = untrimmed_lane_points_[from];
          const Polyline& out = untrimmed_lane_points_[to];
          const double in_width = network_.intersections[network_.roads[road_link.start_road].end_intersection].width_m;
          const double out_width =
              network_.intersections[network_.roads[road_link.end_road].start_intersection].width_m;
          const double in_at = model::polyline_length_m(in) - in_width;
          points = model::lane_link_curve(model::point_at_m(in, in_at), model::direction_at_m(in, in_at),
                                          model::point_at_m(out, out_width), model::direction_at_m(out, out_width),
                                          in_width, out_width);
        }
        Drivable link;
        link.id = model_.drivables[from].id + "_TO_" + model_.drivables[to].id;
        link.kind = DrivableKind::lane_link;
        link.length_m = model::polyline_length_m(points);
        if (!(link.length_m > 0.0)) {
          bad_link_ = "intersections[" + std::to_string(i) + "] (" + node.id + "): lane link " +
                      model_.drivables[from].id + " -> " + model_.drivables[to].id +
                      " has no length; expected points that do not all coincide";
        }
        link.max_speed_mps = kLinkMaxSpeed;
        link.turn = road_link.kind;
        link.start_lane = from;
        link.end_lane = to;
        link.road_link = rl;
        const auto d = static_cast<std::uint32_t>(model_.drivables.size());
        model_.drivables.push_back(std::move(link));
        drivable_points_.push_back(std::move(points));
        intersection_links_[i].push_back(d);
        lane_out_links_[from].push_back(d);
      }
    }
  }
  for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
    model_.drivables[lane].first_out_link = static_cast<std::uint32_t>(model_.out_links.size());
    model_.drivables[lane].out_link_count = static_cast<std::uint32_t>(lane_out_links_[lane].size());
    model_.out_links.insert(model_.out_links.end(), lane_out_links_[lane].begin(), lane_out_links_[lane].end());
  }
}

void Builder::build_crosses() {
  std::vector<std::vector<std::uint32_t>> per_link(model_.drivables.size());
  for (const std::vector<std::uint32_t>& links : intersection_links_) {
    for (std::size_t a = 0; a < links.size(); ++a) {
      for (std::size_t b = a + 1; b < links.size(); ++b) {
        const auto hit = model::first_crossing(drivable_points_[links[a]], drivable_points_[links[b]]);
        if (!hit) continue;
        Cross cross;
        cross.link[0] = links[a];
        cross.link[1] = links[b];
        cross.distance_m[0] = hit->first;
        cross.distance_m[1] = hit->second;
        const auto c = static_cast<std::uint32_t>(model_.crosses.size());
        model_.crosses.push_back(cross);
        per_link[links[a]].push_back(c);
        per_link[links[b]].push_back(c);
      }
    }
  }
  for (std::uint32_t d = model_.lane_count; d < model_.drivables.size(); ++d) {
    std::vector<std::uint32_t>& list = per_link[d];
    const auto distance_on_d = [&](std::uint32_t c) {
      const Cross& cross = model_.crosses[c];
      return cross.distance_m[cross.link[0] == d ? 0 : 1];
    };
    std::stable_sort(list.begin(), list.end(),
                     [&](std::uint32_t x, std::uint32_t y) { return distance_on_d(x) < distance_on_d(y); });
    model_.drivables[d].first_cross = static_cast<std::uint32_t>(model_.link_crosses.size());
    model_.drivables[d].cross_count = static_cast<std::uint32_t>(list.size());
    model_.link_crosses.insert(model_.link_crosses.end(), list.begin(), list.end());
  }
}

}  // namespace kernel::model_build
