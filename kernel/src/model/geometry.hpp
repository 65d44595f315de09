// Plane geometry of the build phase: polylines of lanes and lane links, their lengths, and the conflict points of
// two lane links, computed as CityFlow computes them so that lengths and crossings match its networks.
#pragma once

#include <optional>
#include <vector>

#include "kernel/spec/network_spec.hpp"

namespace kernel::model {

using Point = spec::PointSpec;
using Polyline = std::vector<Point>;

// Length of a polyline, metres.
double polyline_length_m(const Polyline& points);

// The point `distance_m` along a polyline (clamped to its ends).
Point point_at_m(const Polyline& points, double distance_m);

// The unit direction of the polyline segment that contains `distance_m` (the last segment beyond the end).
Point direction_at_m(const Polyline& points, double distance_m);

// The centre lines of a road's lanes: lane k sits to the right of the (possibly trimmed) road polyline, offset by
// the widths of lanes 0..k-1 plus half its own. `trim_start_m`/`trim_end_m` shorten the road polyline first.
std::vector<Polyline> lane_centre_lines(const Polyline& road, const std::vector<double>& lane_widths_m,
                                        double trim_start_m, double trim_end_m);

// The 11-point cubic Bezier CityFlow draws for a lane link that lists no points, from `start` heading
// `start_direction` to `end` heading `end_direction`; the widths are those of the intersection at each end.
Polyline lane_link_curve(Point start, Point start_direction, Point end, Point end_direction,
                         double start_intersection_width_m, double end_intersection_width_m);

// The first crossing of polyline `a` with polyline `b` (scanning `a` segment by segment, then `b`), as the distances
// along each, metres; nullopt when they do not meet. Parallel segments never cross.
std::optional<std::pair<double, double>> first_crossing(const Polyline& a, const Polyline& b);

}  // namespace kernel::model
