#include "model/geometry.hpp"

#include <cmath>

namespace kernel::model {
namespace {

constexpr double kEps = 1e-8;

Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
Point operator*(Point a, double k) { return {a.x * k, a.y * k}; }
double length(Point a) { return std::sqrt(a.x * a.x + a.y * a.y); }
Point unit(Point a) {
  const double l = length(a);
  return {a.x / l, a.y / l};
}
double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
// -1, 0 or +1 with a dead band of kEps, as CityFlow's Point::sign.
int sign(double x) { return static_cast<int>(x + kEps > 0) - static_cast<int>(x < kEps); }
// The right-hand normal of a unit direction.
Point right_of(Point u) { return {u.y, -u.x}; }
Point lerp(Point a, Point b, double t) { return a + (b - a) * t; }
bool on_segment(Point a, Point b, Point p) {
  return sign(cross(b - a, p - a)) == 0 && sign(dot(p - a, p - b)) <= 0;
}

}  // namespace

double polyline_length_m(const Polyline& points) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) total += length(points[i + 1] - points[i]);
  return total;
}

Point point_at_m(const Polyline& points, double distance_m) {
  double remaining = distance_m;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double segment = length(points[i + 1] - points[i]);
    if (remaining <= segment && segment > 0.0) return lerp(points[i], points[i + 1], remaining / segment);
    remaining -= segment;
  }
  return points.back();
}

Point direction_at_m(const Polyline& points, double distance_m) {
  double remaining = distance_m;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double segment = length(points[i + 1] - points[i]);
    if (remaining < segment) return unit(points[i + 1] - points[i]);
    remaining -= segment;
  }
  return unit(points[points.size() - 1] - points[points.size() - 2]);
}

std::vector<Polyline> lane_centre_lines(const Polyline& road, const std::vector<double>& lane_widths_m,
                                        double trim_start_m, double trim_end_m) {
  Polyline base = road;
  const std::size_t n = base.size();
  if (trim_start_m > 0.0) base[0] = road[0] + unit(road[1] - road[0]) * trim_start_m;
  if (trim_end_m > 0.0) base[n - 1] = road[n - 1] - unit(road[n - 1] - road[n - 2]) * trim_end_m;
  std::vector<Polyline> lanes;
  double inner_m = 0.0;
  for (const double width : lane_widths_m) {
    const double offset = inner_m + width / 2.0;
    Polyline line;
    line.reserve(n);
    for (std::size_t j = 0; j < n; ++j) {
      Point u;
      if (j == 0) {
        u = unit(base[1] - base[0]);
      } else if (j + 1 == n) {
        u = unit(base[j] - base[j - 1]);
      } else {
        u = unit(unit(base[j + 1] - base[j]) + unit(base[j] - base[j - 1]));
      }
      line.push_back(base[j] + right_of(u) * offset);
    }
    lanes.push_back(std::move(line));
    inner_m += width;
  }
  return lanes;
}

Polyline lane_link_curve(Point start, Point start_direction, Point end, Point end_direction,
                         double start_intersection_width_m, double end_intersection_width_m) {
  constexpr double kShortControl = 5.0;
  const double span = length(end - start);
  Point gap1 = start_direction * (span * 0.5);
  Point gap2 = end_direction * (-span * 0.5);
  if (dot(gap1, gap1) < 25.0 && start_intersection_width_m >= 5.0) gap1 = start_direction * kShortControl;
  if (dot(gap2, gap2) < 25.0 && end_intersection_width_m >= 5.0) gap2 = end_direction * kShortControl;
  const Point mid1 = start + gap1;
  const Point mid2 = end + gap2;
  constexpr int kSegments = 10;
  Polyline curve;
  curve.reserve(kSegments + 1);
  for (int i = 0; i <= kSegments; ++i) {
    const double t = i / static_cast<double>(kSegments);
    const Point p1 = lerp(start, mid1, t);
    const Point p2 = lerp(mid1, mid2, t);
    const Point p3 = lerp(mid2, end, t);
    curve.push_back(lerp(lerp(p1, p2, t), lerp(p2, p3, t), t));
  }
  return curve;
}

std::optional<std::pair<double, double>> first_crossing(const Polyline& a, const Polyline& b) {
  double along_a = 0.0;
  for (std::size_t ia = 0; ia + 1 < a.size(); ++ia) {
    const Point a1 = a[ia], a2 = a[ia + 1];
    double along_b = 0.0;
    for (std::size_t ib = 0; ib + 1 < b.size(); ++ib) {
      const Point b1 = b[ib], b2 = b[ib + 1];
      // CityFlow skips a segment of `b` parallel to the current segment of `a` without adding its length to the
      // distance along `b`; kept, so that conflict points sit where CityFlow puts them.
      if (sign(cross(a2 - a1, b2 - b1)) == 0) continue;
      const Point u = a2 - a1;
      const Point p = a1 + u * (cross(b1 - a1, b2 - b1) / cross(u, b2 - b1));
      if (on_segment(a1, a2, p) && on_segment(b1, b2, p)) {
        return std::make_pair(along_a + length(p - a1), along_b + length(p - b1));
      }
      along_b += length(b2 - b1);
    }
    along_a += length(a2 - a1);
  }
  return std::nullopt;
}

}  // namespace kernel::model
