#include "kernel/scenarios/builtin_scenarios.hpp"

#include <cstdlib>

namespace kernel {
namespace {

using spec::FlowSpec;
using spec::IntersectionSpec;
using spec::PointSpec;
using spec::RoadSpec;
using spec::ScenarioSpec;
using spec::VehicleTypeSpec;

constexpr double kRingLengthPerVehicle = 230.0 / 22.0;
constexpr double kCrossingWidth = 10.0;
constexpr double kLaneWidth = 3.2;
constexpr double kSpeedLimit = 11.111;

// The CityFlow vehicle of the CoLight datasets.
VehicleTypeSpec cityflow_vehicle() {
  VehicleTypeSpec v;
  v.length_m = 5.0;
  v.width_m = 2.0;
  v.max_accel_mps2 = 2.0;
  v.max_decel_mps2 = 4.5;
  v.usual_accel_mps2 = 2.0;
  v.usual_decel_mps2 = 4.5;
  v.min_gap_m = 2.5;
  v.max_speed_mps = kSpeedLimit;
  v.headway_s = 2.0;
  return v;
}

ScenarioSpec ring(std::uint32_t vehicles) {
  ScenarioSpec scenario;
  scenario.name = vehicles == 22 ? "ring" : "ring:" + std::to_string(vehicles);
  const double length = kRingLengthPerVehicle * vehicles;
  const double side = length / 4.0;
  IntersectionSpec node;
  node.id = "ring_node";
  node.is_virtual = true;
  node.roads = {0};
  scenario.network.intersections.push_back(node);
  RoadSpec road;
  road.id = "ring";
  road.points = {{0, 0}, {side, 0}, {side, side}, {0, side}, {0, 0}};
  road.lanes = {{0.0, 30.0}};  // width 0: the lane is the polyline itself, exactly `length` long
  scenario.network.roads.push_back(road);
  VehicleTypeSpec idm;  // the paper's SUMO vType
  idm.length_m = 5.0;
  idm.max_accel_mps2 = 2.6;
  idm.max_decel_mps2 = 9.0;
  idm.usual_accel_mps2 = 2.6;
  idm.usual_decel_mps2 = 4.5;
  idm.min_gap_m = 0.0;
  idm.max_speed_mps = 30.0;
  idm.headway_s = 1.0;
  for (std::uint32_t k = 0; k < vehicles; ++k) {
    spec::PlacedVehicleSpec placed;
    placed.vehicle = idm;
    placed.route_roads = {0};
    placed.route_loops = true;
    placed.position_m = length - kRingLengthPerVehicle * k;  // evenly spaced, the first at the lane's end
    scenario.placed_vehicles.push_back(placed);
  }
  return scenario;
}

// Directions of travel: 0 east (+x), 1 north (+y), 2 west, 3 south.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

// A grid of rows x cols signalised crossings `spacing` apart, ringed by virtual boundary nodes; returns the road
// index of (x, y, direction) through `road_at`.
struct Grid {
  ScenarioSpec scenario;
  int cols = 0;
  int rows = 0;
  std::vector<int> road_index;  // per (x, y, dir) on the (cols + 2) x (rows + 2) lattice, -1 when absent
  int at(int x, int y, int dir) const { return road_index[(static_cast<std::size_t>(y) * (cols + 2) + x) * 4 + dir]; }
  bool inside(int x, int y) const { return x >= 1 && x <= cols && y >= 1 && y <= rows; }
};

Grid make_grid(int cols, int rows, double spacing) {
  Grid grid;
  grid.cols = cols;
  grid.rows = rows;
  spec::NetworkSpec& net = grid.scenario.network;
  std::vector<int> node_index(static_cast<std::size_t>(cols + 2) * (rows + 2), -1);
  const auto node_at = [&](int x, int y) -> int& { return node_index[static_cast<std::size_t>(y) * (cols + 2) + x]; };
  for (int y = 0; y <= rows + 1; ++y) {
    for (int x = 0; x <= cols + 1; ++x) {
      const bool inner = grid.inside(x, y);
      const bool boundary = !inner && ((x >= 1 && x <= cols) || (y >= 1 && y <= rows));
      if (!inner && !boundary) continue;
      IntersectionSpec node;
      node.id = "intersection_" + std::to_string(x) + "_" + std::to_string(y);
      node.point = {x * spacing, y * spacing};
      node.is_virtual = !inner;
      node.width_m = inner ? kCrossingWidth : 0.0;
      node_at(x, y) = static_cast<int>(net.intersections.size());
      net.intersections.push_back(node);
    }
  }
  grid.road_index.assign(static_cast<std::size_t>(cols + 2) * (rows + 2) * 4, -1);
  for (int y = 0; y <= rows + 1; ++y) {
    for (int x = 0; x <= cols + 1; ++x) {
      if (node_at(x, y) < 0) continue;
      for (int dir = 0; dir < 4; ++dir) {
        const int nx = x + kDx[dir];
        const int ny = y + kDy[dir];
        if (nx < 0 || ny < 0 || nx > cols + 1 || ny > rows + 1 || node_at(nx, ny) < 0) continue;
        if (!grid.inside(x, y) && !grid.inside(nx, ny)) continue;
        RoadSpec road;
        road.id = "road_" + std::to_string(x) + "_" + std::to_string(y) + "_" + std::to_string(dir);
        road.start_intersection = static_cast<std::uint32_t>(node_at(x, y));
        road.end_intersection = static_cast<std::uint32_t>(node_at(nx, ny));
        road.points = {{x * spacing, y * spacing}, {nx * spacing, ny * spacing}};
        road.lanes = {{kLaneWidth, kSpeedLimit}, {kLaneWidth, kSpeedLimit}, {kLaneWidth, kSpeedLimit}};
        const auto r = static_cast<std::uint32_t>(net.roads.size());
        grid.road_index[(static_cast<std::size_t>(y) * (cols + 2) + x) * 4 + dir] = static_cast<int>(r);
        net.intersections[road.start_intersection].roads.push_back(r);
        net.intersections[road.end_intersection].roads.push_back(r);
        net.roads.push_back(road);
      }
    }
  }
  // Movements: lane 0 turns left, lane 1 goes straight, lane 2 turns right; four phases, right turns always go.
  for (int y = 1; y <= rows; ++y) {
    for (int x = 1; x <= cols; ++x) {
      IntersectionSpec& node = net.intersections[static_cast<std::size_t>(node_at(x, y))];
      std::vector<std::uint32_t> straight[2], left[2], right;
      for (int dir = 0; dir < 4; ++dir) {
        const int incoming = grid.at(x - kDx[dir], y - kDy[dir], dir);
        const struct {
          spec::TurnKind kind;
          int out_dir;
          std::uint32_t lane;
        } moves[3] = {{spec::TurnKind::turn_left, (dir + 1) % 4, 0},
                      {spec::TurnKind::go_straight, dir, 1},
                      {spec::TurnKind::turn_right, (dir + 3) % 4, 2}};
        for (const auto& move : moves) {
          const int outgoing = grid.at(x, y, move.out_dir);
          spec::RoadLinkSpec link;
          link.kind = move.kind;
          link.start_road = static_cast<std::uint32_t>(incoming);
          link.end_road = static_cast<std::uint32_t>(outgoing);
          link.lane_links = {{move.lane, move.lane, {}}};
          const auto index = static_cast<std::uint32_t>(node.road_links.size());
          node.road_links.push_back(link);
          const int axis = dir % 2;  // 0: east-west, 1: north-south
          if (move.kind == spec::TurnKind::go_straight) straight[axis].push_back(index);
          if (move.kind == spec::TurnKind::turn_left) left[axis].push_back(index);
          if (move.kind == spec::TurnKind::turn_right) right.push_back(index);
        }
      }
      const auto phase = [&](std::int64_t ms, const std::vector<std::uint32_t>& green) {
        spec::PhaseSpec p;
        p.duration_ms = ms;
        p.green_road_links = green;
        p.green_road_links.insert(p.green_road_links.end(), right.begin(), right.end());
        node.phases.push_back(p);
      };
      phase(30'000, straight[0]);
      phase(15'000, left[0]);
      phase(30'000, straight[1]);
      phase(15'000, left[1]);
    }
  }
  return grid;
}

FlowSpec flow(std::vector<std::uint32_t> roads, double per_hour) {
  FlowSpec f;
  f.vehicle = cityflow_vehicle();
  f.route_anchors = roads;
  f.route_roads = std::move(roads);
  f.interval_ms = static_cast<std::int64_t>(3'600'000.0 / per_hour + 0.5);
  return f;
}

ScenarioSpec intersection() {
  Grid grid = make_grid(1, 1, 300.0 + kCrossingWidth);
  grid.scenario.name = "intersection";
  for (int dir = 0; dir < 4; ++dir) {
    const double per_hour = dir % 2 == 0 ? 300.0 : 90.0;  // West-East both ways, South-North both ways
    const auto in = static_cast<std::uint32_t>(grid.at(1 - kDx[dir], 1 - kDy[dir], dir));
    for (const int out_dir : {(dir + 1) % 4, dir, (dir + 3) % 4}) {
      grid.scenario.flows.push_back(flow({in, static_cast<std::uint32_t>(grid.at(1, 1, out_dir))}, per_hour));
    }
  }
  return grid.scenario;
}

ScenarioSpec grid_scenario(int cols, int rows) {
  Grid grid = make_grid(cols, rows, 300.0);
  grid.scenario.name = "grid:" + std::to_string(rows) + "x" + std::to_string(cols);
  for (int dir = 0; dir < 4; ++dir) {
    // Every boundary entry in this direction: start outside, run straight across the grid.
    for (int k = 1; k <= (dir % 2 == 0 ? rows : cols); ++k) {
      int x = dir == 0 ? 0 : dir == 2 ? cols + 1 : k;
      int y = dir == 1 ? 0 : dir == 3 ? rows + 1 : k;
      if (dir % 2 == 0) y = k;
      std::vector<std::uint32_t> roads;
      while (true) {
        const int r = grid.at(x, y, dir);
        if (r < 0) break;
        roads.push_back(static_cast<std::uint32_t>(r));
        x += kDx[dir];
        y += kDy[dir];
        if (!grid.inside(x, y)) break;
      }
      grid.scenario.flows.push_back(flow(roads, 600.0));
    }
  }
  return grid.scenario;
}

bool parse_positive(const std::string& text, int* value) {
  if (text.empty() || text.size() > 6) return false;
  char* end = nullptr;
  const long parsed = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || parsed < 1) return false;
  *value = static_cast<int>(parsed);
  return true;
}

}  // namespace

bool is_builtin_scenario(const std::string& name) {
  return name == "ring" || name == "intersection" || name.rfind("ring:", 0) == 0 || name.rfind("grid:", 0) == 0;
}

Expected<ScenarioSpec> builtin_scenario(const std::string& name) {
  if (name == "ring") return ring(22);
  if (name == "intersection") return intersection();
  if (name.rfind("ring:", 0) == 0) {
    int vehicles = 0;
    if (!parse_positive(name.substr(5), &vehicles)) {
      return Error{"--scenario " + name + ": expected ring:N with N a positive number of vehicles"};
    }
    return ring(static_cast<std::uint32_t>(vehicles));
  }
  if (name.rfind("grid:", 0) == 0) {
    const std::string size = name.substr(5);
    const std::size_t x = size.find('x');
    int rows = 0;
    int cols = 0;
    if (x == std::string::npos || !parse_positive(size.substr(0, x), &rows) ||
        !parse_positive(size.substr(x + 1), &cols) || rows > 100 || cols > 100) {
      return Error{"--scenario " + name + ": expected grid:RxC with R and C from 1 to 100"};
    }
    return grid_scenario(cols, rows);
  }
  return Error{"--scenario " + name + ": not a built-in scenario; expected ring, ring:N, intersection or grid:RxC"};
}

}  // namespace kernel
