// CityFlow roadnet.json -> NetworkSpec, field by field as CityFlow reads it, with stricter checks than CityFlow
// (which maps an unknown turn type to 0 and ignores dangling ids).
#include "kernel/spec/cityflow_roadnet.hpp"

#include <cmath>
#include <string>

#include "id_index.hpp"
#include "json_field.hpp"

namespace kernel::spec {
namespace {

PointSpec read_point(const JsonField& field) { return {field.member("x").number(), field.member("y").number()}; }

std::vector<PointSpec> read_points(const JsonField& field, std::size_t minimum) {
  const std::size_t count = field.array_size();
  if (count < minimum) field.fail("expected at least " + std::to_string(minimum) + " points, got " + std::to_string(count));
  std::vector<PointSpec> points;
  points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) points.push_back(read_point(field.element(i)));
  return points;
}

std::uint32_t lookup(const IdIndex& index, const JsonField& field, const char* what) {
  const std::string id = field.text();
  const std::optional<std::uint32_t> found = index.find(id);
  if (!found) field.fail("unknown " + std::string(what) + " id '" + id + "'");
  return *found;
}

TurnKind read_turn_kind(const JsonField& field) {
  const std::string type = field.text();
  if (type == "go_straight") return TurnKind::go_straight;
  if (type == "turn_left") return TurnKind::turn_left;
  if (type == "turn_right") return TurnKind::turn_right;
  field.fail("expected \"go_straight\", \"turn_left\" or \"turn_right\", got \"" + type + "\"");
}

RoadSpec read_road(const JsonField& field, const IdIndex& intersections) {
  RoadSpec road;
  road.id = field.member("id").text();
  road.start_intersection = lookup(intersections, field.member("startIntersection"), "intersection");
  road.end_intersection = lookup(intersections, field.member("endIntersection"), "intersection");
  road.points = read_points(field.member("points"), 2);
  const JsonField lanes = field.member("lanes");
  const std::size_t lane_count = lanes.array_size();
  if (lane_count == 0) lanes.fail("expected at least one lane");
  for (std::size_t i = 0; i < lane_count; ++i) {
    const JsonField lane = lanes.element(i);
    road.lanes.push_back({lane.member("width").non_negative_number(true),
                          lane.member("maxSpeed").non_negative_number(true)});
  }
  return road;
}

RoadLinkSpec read_road_link(const JsonField& field, std::uint32_t here, const NetworkSpec& network,
                            const IdIndex& roads) {
  RoadLinkSpec link;
  link.kind = read_turn_kind(field.member("type"));
  const JsonField start = field.member("startRoad");
  const JsonField end = field.member("endRoad");
  link.start_road = lookup(roads, start, "road");
  link.end_road = lookup(roads, end, "road");
  if (network.roads[link.start_road].end_intersection != here) start.fail("road does not end at this intersection");
  if (network.roads[link.end_road].start_intersection != here) end.fail("road does not start at this intersection");
  const std::size_t start_lanes = network.roads[link.start_road].lanes.size();
  const std::size_t end_lanes = network.roads[link.end_road].lanes.size();
  const JsonField lane_links = field.member("laneLinks");
  for (std::size_t i = 0; i < lane_links.array_size(); ++i) {
    const JsonField lane_link = lane_links.element(i);
    LaneLinkSpec spec;
    spec.start_lane = static_cast<std::uint32_t>(
        lane_link.member("startLaneIndex").integer(0, static_cast<std::int64_t>(start_lanes) - 1));
    spec.end_lane = static_cast<std::uint32_t>(
        lane_link.member("endLaneIndex").integer(0, static_cast<std::int64_t>(end_lanes) - 1));
    if (lane_link.has("points")) spec.points = read_points(lane_link.member("points"), 0);
    link.lane_links.push_back(std::move(spec));
  }
  return link;
}

std::vector<PhaseSpec> read_phases(const JsonField& light, std::size_t road_link_count) {
  const JsonField phases = light.member("lightphases");
  const std::size_t count = phases.array_size();
  if (count == 0) phases.fail("expected at least one phase");
  std::vector<PhaseSpec> result;
  for (std::size_t i = 0; i < count; ++i) {
    const JsonField phase = phases.element(i);
    PhaseSpec spec;
    const JsonField time = phase.member("time");
    const double seconds = time.non_negative_number(true);
    if (seconds > 1e9) time.fail("expected a phase time of at most 1e9 s");
    spec.duration_ms = std::llround(seconds * 1000.0);
    if (spec.duration_ms < 1) time.fail("expected a phase time of at least 0.001 s");
    const JsonField green = phase.member("availableRoadLinks");
    for (std::size_t k = 0; k < green.array_size(); ++k) {
      spec.green_road_links.push_back(static_cast<std::uint32_t>(
          green.element(k).integer(0, static_cast<std::int64_t>(road_link_count) - 1)));
    }
    result.push_back(std::move(spec));
  }
  return result;
}

NetworkSpec read_network(const JsonField& root) {
  NetworkSpec network;
  IdIndex intersection_index;
  const JsonField intersections = root.member("intersections");
  for (std::size_t i = 0; i < intersections.array_size(); ++i) {
    const JsonField field = intersections.element(i);
    IntersectionSpec spec;
    const JsonField id = field.member("id");
    spec.id = id.text();
    spec.point = read_point(field.member("point"));
    spec.is_virtual = field.member("virtual").boolean();
    if (!intersection_index.add(spec.id, static_cast<std::uint32_t>(i))) {
      id.fail("duplicate intersection id '" + spec.id + "'");
    }
    network.intersections.push_back(std::move(spec));
  }

  IdIndex road_index;
  const JsonField roads = root.member("roads");
  for (std::size_t i = 0; i < roads.array_size(); ++i) {
    RoadSpec road = read_road(roads.element(i), intersection_index);
    if (!road_index.add(road.id, static_cast<std::uint32_t>(i))) {
      roads.element(i).member("id").fail("duplicate road id '" + road.id + "'");
    }
    network.roads.push_back(std::move(road));
  }

  // Second pass: what an intersection says about roads needs every road to be known.
  for (std::size_t i = 0; i < intersections.array_size(); ++i) {
    const JsonField field = intersections.element(i);
    IntersectionSpec& spec = network.intersections[i];
    const auto here = static_cast<std::uint32_t>(i);
    if (field.has("roads")) {
      const JsonField listed = field.member("roads");
      for (std::size_t k = 0; k < listed.array_size(); ++k) {
        const std::uint32_t road = lookup(road_index, listed.element(k), "road");
        if (network.roads[road].start_intersection != here && network.roads[road].end_intersection != here) {
          listed.element(k).fail("road '" + network.roads[road].id + "' neither starts nor ends here");
        }
        spec.roads.push_back(road);
      }
    } else {
      // The older roadnet form (the paper's LA 1x4) omits `roads`: it is every road that touches the intersection.
      for (std::uint32_t road = 0; road < network.roads.size(); ++road) {
        if (network.roads[road].start_intersection == here || network.roads[road].end_intersection == here) {
          spec.roads.push_back(road);
        }
      }
    }
    if (spec.is_virtual) continue;  // CityFlow reads no width, links or signal for a boundary
    spec.width_m = field.member("width").non_negative_number();
    const JsonField links = field.member("roadLinks");
    for (std::size_t k = 0; k < links.array_size(); ++k) {
      spec.road_links.push_back(read_road_link(links.element(k), here, network, road_index));
    }
    spec.phases = read_phases(field.member("trafficLight"), spec.road_links.size());
  }
  return network;
}

}  // namespace

Expected<NetworkSpec> load_cityflow_roadnet(std::string_view text, std::string_view file) {
  try {
    const nlohmann::json document = parse_json_document(text, file);
    return read_network(JsonField(document, file));
  } catch (const SpecFailure& failure) {
    return Error{failure.message};
  }
}

}  // namespace kernel::spec
