// NetworkSpec: a road network as described by its source (CityFlow roadnet.json or a built-in generator), checked
// for consistency but not yet compiled into a Model. Plain data; ids are kept as strings for error messages.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kernel::spec {

// A point of a polyline, in metres.
struct PointSpec {
  double x = 0.0;
  double y = 0.0;
};

// One lane of a road: width (m) and speed limit (m/s).
struct LaneSpec {
  double width_m = 0.0;
  double max_speed_mps = 0.0;
};

// A directed road between two intersections; lane 0 is the innermost (nearest the polyline).
struct RoadSpec {
  std::string id;
  std::uint32_t start_intersection = 0;  // index into NetworkSpec::intersections
  std::uint32_t end_intersection = 0;    // index into NetworkSpec::intersections
  std::vector<PointSpec> points;         // at least two
  std::vector<LaneSpec> lanes;           // at least one
};

// The movement a road link makes through an intersection, in CityFlow's priority order (straight highest).
enum class TurnKind : std::uint8_t { turn_right = 1, turn_left = 2, go_straight = 3 };

// A lane-to-lane connection inside a road link; lane indices are checked against the two roads' lane counts.
struct LaneLinkSpec {
  std::uint32_t start_lane = 0;
  std::uint32_t end_lane = 0;
  std::vector<PointSpec> points;  // empty: the model builds a Bezier curve between the lane ends
};

// A road-to-road movement through an intersection: from a road ending here to a road starting here.
struct RoadLinkSpec {
  TurnKind kind = TurnKind::go_straight;
  std::uint32_t start_road = 0;  // index into NetworkSpec::roads
  std::uint32_t end_road = 0;    // index into NetworkSpec::roads
  std::vector<LaneLinkSpec> lane_links;
};

// A signal phase: how long it lasts (integer milliseconds) and which of the intersection's road links are green.
struct PhaseSpec {
  std::int64_t duration_ms = 0;
  std::vector<std::uint32_t> green_road_links;  // indices into IntersectionSpec::road_links
};

// A junction; virtual ones are network boundaries (sources and sinks) without width, links or signal.
struct IntersectionSpec {
  std::string id;
  PointSpec point;
  bool is_virtual = false;
  double width_m = 0.0;
  std::vector<std::uint32_t> roads;  // every road starting or ending here (derived when the file omits it)
  std::vector<RoadLinkSpec> road_links;
  std::vector<PhaseSpec> phases;     // empty for virtual intersections
};

// A whole road network.
struct NetworkSpec {
  std::vector<IntersectionSpec> intersections;
  std::vector<RoadSpec> roads;
};

}  // namespace kernel::spec
