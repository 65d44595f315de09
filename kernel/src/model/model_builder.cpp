#include "kernel/model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include "kernel/random/mt19937.hpp"
#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "model/geometry.hpp"

namespace kernel {
namespace {

using model::Polyline;

// Random streams the build phase draws from (the run phase uses others, see state.hpp).
constexpr std::uint64_t kDriverSpreadStream = 0x53505244;   // "SPRD": per-vehicle IDM parameters

// Longest lagged-dynamics substep, in actuator lags, that RK4 steps stably with a margin (see build()).
constexpr double kStableLagMultiple = 2.5;

std::string fmt(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string roadnet_name(const spec::ScenarioSpec& scenario) {
  return scenario.roadnet_path.empty() ? "scenario " + scenario.name : scenario.roadnet_path;
}

// The builder's working state: the Model under construction plus the geometry it needs only while building.
class Builder {
 public:
  Builder(const spec::ScenarioSpec& scenario, const ModelOptions& options)
      : scenario_(scenario), network_(scenario.network), options_(options) {}

  Expected<Model> build();

 private:
  std::optional<Error> build_lanes();
  void build_links();
  void build_crosses();
  std::optional<Error> build_signals();
  std::optional<Error> build_spawns();
  std::optional<Error> build_cameras();
  std::optional<Error> check_capacity();
  std::optional<std::uint32_t> plan_path(const std::vector<std::uint32_t>& roads, std::uint32_t first_lane,
                                         bool loops);
  std::uint32_t vehicle_type(const spec::VehicleTypeSpec& spec);
  DriverParams driver_params(const VehicleType& type, std::uint32_t ordinal) const;
  std::uint32_t lane_drivable(std::uint32_t road, std::uint32_t lane) const {
    return road_first_lane_[road] + lane;
  }

  const spec::ScenarioSpec& scenario_;
  const spec::NetworkSpec& network_;
  const ModelOptions& options_;
  Model model_;
  std::vector<std::uint32_t> road_first_lane_;
  std::vector<Polyline> drivable_points_;       // trimmed centre lines of lanes, then link curves
  std::vector<Polyline> untrimmed_lane_points_;  // CityFlow draws link curves from these
  std::vector<std::vector<std::uint32_t>> intersection_links_;
  std::vector<std::vector<std::uint32_t>> lane_out_links_;
  std::map<std::pair<std::vector<std::uint32_t>, std::pair<std::uint32_t, bool>>, std::uint32_t> path_cache_;
  std::string bad_link_;  // the first lane link without length, reported after build_links
};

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
      return Error{roadnet_name(scenario_) + ": roads[" + std::to_string(r) + "] (" + road.id +
                       "): lane length " + fmt(road_length - trim_start - trim_end) + " m after the widths of " +
                       start.id + " and " + end.id + "; expected a positive length"};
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

std::optional<Error> Builder::build_signals() {
  std::vector<std::uint32_t> signal_of(network_.intersections.size(), kNone);
  for (std::uint32_t i = 0; i < network_.intersections.size(); ++i) {
    const spec::IntersectionSpec& node = network_.intersections[i];
    if (node.is_virtual || node.phases.empty()) continue;
    Signal signal;
    signal.intersection = i;
    signal.first_phase = static_cast<std::uint32_t>(model_.phases.size());
    signal.phase_count = static_cast<std::uint32_t>(node.phases.size());
    signal.road_link_count = static_cast<std::uint32_t>(node.road_links.size());
    signal.first_green = static_cast<std::uint32_t>(model_.phase_green.size());
    for (const spec::PhaseSpec& phase : node.phases) {
      model_.phases.push_back({phase.duration_ms});
      const std::size_t row = model_.phase_green.size();
      model_.phase_green.resize(row + node.road_links.size(), 0);
      for (const std::uint32_t green : phase.green_road_links) model_.phase_green[row + green] = 1;
    }
    signal_of[i] = static_cast<std::uint32_t>(model_.signals.size());
    model_.signals.push_back(signal);
    model_.signal_ids.push_back(node.id);
  }
  for (std::uint32_t i = 0; i < network_.intersections.size(); ++i) {
    for (const std::uint32_t d : intersection_links_[i]) model_.drivables[d].signal = signal_of[i];
  }
  if (options_.use_signal_plan && scenario_.signal_plan) {
    const spec::SignalPlanSpec& plan = *scenario_.signal_plan;
    for (std::uint32_t column = 0; column < plan.intersections.size(); ++column) {
      const std::uint32_t s = signal_of[plan.intersections[column]];
      if (s == kNone) {
        return Error{scenario_.signal_plan_path + ": column " + std::to_string(column + 1) + " (" +
                         network_.intersections[plan.intersections[column]].id +
                         "): this intersection has no traffic light; expected a signalised intersection"};
      }
      model_.signals[s].plan_column = column;
      for (std::size_t row = 0; row < plan.phase_by_second.size(); ++row) {
        if (plan.phase_by_second[row][column] >= model_.signals[s].phase_count) {
          return Error{scenario_.signal_plan_path + ": row " + std::to_string(row + 2) + ", column " +
                           std::to_string(column + 1) + ": phase " +
                           std::to_string(plan.phase_by_second[row][column]) + " of " +
                           model_.signal_ids[s] + "; expected a phase index below " +
                           std::to_string(model_.signals[s].phase_count)};
        }
      }
    }
    model_.plan_phase_by_second = plan.phase_by_second;
  }
  return std::nullopt;
}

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

// Whether lane `lane` has a lane link into road `road`.
bool lane_leads_to(const Model& model, std::uint32_t lane, std::uint32_t road) {
  const Drivable& d = model.drivables[lane];
  for (std::uint32_t j = 0; j < d.out_link_count; ++j) {
    if (model.drivables[model.drivables[model.out_links[d.first_out_link + j]].end_lane].road == road) return true;
  }
  return false;
}

// GCC 5's uniform integer distribution over [0, k] from mt19937 draws (libstdc++'s downscaling: the draw range
// 2^32 - 1 is cut into k + 1 equal buckets, a draw past the last whole bucket is thrown away).
std::uint32_t gcc_uniform_int(random::Mt19937& engine, std::uint32_t k) {
  const std::uint64_t buckets = std::uint64_t{k} + 1;
  const std::uint64_t scaling = 0xFFFFFFFFull / buckets;
  const std::uint64_t past = buckets * scaling;
  std::uint64_t draw = 0;
  do {
    draw = engine();
  } while (draw >= past);
  return static_cast<std::uint32_t>(draw / scaling);
}

// The 2019 build's next lane (reference/paper-cityflow-notes.md, rule 4): the link whose end lane sits at the
// same relative place across the road, |lanes_next * index_here - lanes_here * index_next| smallest, the first in
// roadnet order on a tie.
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
    const std::uint32_t link = options_.cityflow_version == CityflowVersion::v2019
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

std::uint32_t Builder::vehicle_type(const spec::VehicleTypeSpec& spec) {
  for (std::uint32_t t = 0; t < model_.vehicle_types.size(); ++t) {
    if (static_cast<const spec::VehicleTypeSpec&>(model_.vehicle_types[t]) == spec) return t;
  }
  VehicleType type;
  static_cast<spec::VehicleTypeSpec&>(type) = spec;
  model_.vehicle_types.push_back(type);
  return static_cast<std::uint32_t>(model_.vehicle_types.size() - 1);
}

DriverParams Builder::driver_params(const VehicleType& type, std::uint32_t ordinal) const {
  DriverParams params;
  params.max_speed_mps = type.max_speed_mps;
  params.accel_mps2 = type.max_accel_mps2;
  params.decel_mps2 = type.usual_decel_mps2;
  params.headway_s = type.headway_s;
  params.min_gap_m = type.min_gap_m;
  params.sigma = options_.krauss_sigma;
  params.accel_noise_mps2 = options_.idm_accel_noise_mps2;
  if (options_.driver == DriverKind::idm && options_.idm_spread > 0.0) {
    random::RandomStream stream(model_.seed, kDriverSpreadStream, static_cast<std::uint64_t>(ordinal) * 16u);
    const auto factor = [&] {
      return std::clamp(1.0 + options_.idm_spread * random::standard_normal(stream), 0.5, 1.5);
    };
    params.accel_mps2 *= factor();
    params.decel_mps2 *= factor();
    params.headway_s *= factor();
    params.max_speed_mps *= factor();
  }
  return params;
}

std::optional<Error> Builder::build_spawns() {
  const std::int64_t dt = model_.interval_ms;
  const std::int64_t steps = model_.duration_ms / dt;
  struct Pending {
    std::int64_t time_ms;
    std::uint32_t flow;
    std::uint32_t k;
    std::int32_t priority = 0;
    std::uint32_t lane_draw = 0;    // current: the draw that picks the first lane among those that lead on
    std::uint32_t first_lane = 0;   // 2019: the first lane's index on the first road
  };
  std::vector<Pending> pending;
  const std::string flow_file = scenario_.flow_path.empty() ? "scenario " + scenario_.name : scenario_.flow_path;
  // CityFlow's flow clocks (flow.cpp), in integer milliseconds: a vehicle whenever the time since the last
  // reaches the interval, while the flow's clock is within [startTime, endTime]. Its random draws come from one
  // mt19937 seeded with the scenario seed, in its order: per new vehicle (flows in file order) a priority and a
  // worker-thread pick; then per new vehicle, grouped by first road in road order, the first lane.
  // Each flow's clock on its own (only the steps where it is active), then the draws step by step.
  for (std::uint32_t f = 0; f < scenario_.flows.size(); ++f) {
    const spec::FlowSpec& flow = scenario_.flows[f];
    std::int64_t since_last = flow.interval_ms;
    std::uint32_t made = 0;
    for (std::int64_t step = (flow.start_ms + dt - 1) / dt; step < steps; ++step) {
      const std::int64_t now = step * dt;
      if (flow.end_ms >= 0 && now > flow.end_ms) break;
      for (; since_last >= flow.interval_ms; since_last -= flow.interval_ms) {
        pending.push_back(Pending{now, f, made++});
        if (pending.size() > options_.max_vehicles) {
          return Error{flow_file + ": the flows create more than " + std::to_string(options_.max_vehicles) +
                           " vehicles in " + fmt(static_cast<double>(model_.duration_ms) / 1000.0) +
                           " s; expected at most the vehicle capacity (--max-vehicles)"};
        }
      }
      since_last += dt;
    }
  }
  std::stable_sort(pending.begin(), pending.end(), [](const Pending& x, const Pending& y) {
    if (x.time_ms != y.time_ms) return x.time_ms < y.time_ms;
    return x.flow < y.flow;
  });
  random::Mt19937 cityflow_random(static_cast<std::uint32_t>(model_.seed));
  if (options_.cityflow_version == CityflowVersion::v2019) {
    // The 2019 build (reference/paper-cityflow-notes.md, rules 2 and 3), per new vehicle in time then flow order:
    // its priority; the shuffle of its first road's lane indices (GCC 5's std::shuffle), whose first lane with a
    // link to the second road is its first lane; a new priority only if that one is taken; the thread pick.
    std::set<std::int32_t> taken;
    std::vector<std::uint32_t> order;
    for (Pending& p : pending) {
      p.priority = static_cast<std::int32_t>(cityflow_random());
      const std::vector<std::uint32_t>& roads = scenario_.flows[p.flow].route_roads;
      order.resize(network_.roads[roads.front()].lanes.size());
      for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
      for (std::uint32_t k = 1; k < order.size(); ++k) std::swap(order[k], order[gcc_uniform_int(cityflow_random, k)]);
      p.first_lane = order.front();
      for (const std::uint32_t k : order) {
        if (roads.size() == 1 || lane_leads_to(model_, lane_drivable(roads.front(), k), roads[1])) {
          p.first_lane = k;
          break;
        }
      }
      while (taken.count(p.priority) != 0) p.priority = static_cast<std::int32_t>(cityflow_random());
      taken.insert(p.priority);
      cityflow_random();  // the thread pick
    }
  }
  std::vector<std::size_t> by_first_road;
  for (std::size_t first = 0; first < pending.size() && options_.cityflow_version == CityflowVersion::current;) {
    std::size_t end = first;
    while (end < pending.size() && pending[end].time_ms == pending[first].time_ms) ++end;
    for (std::size_t k = first; k < end; ++k) {
      pending[k].priority = static_cast<std::int32_t>(cityflow_random());
      cityflow_random();  // CityFlow's worker-thread pick
    }
    by_first_road.clear();
    for (std::size_t k = first; k < end; ++k) by_first_road.push_back(k);
    std::stable_sort(by_first_road.begin(), by_first_road.end(), [&](std::size_t x, std::size_t y) {
      return scenario_.flows[pending[x].flow].route_roads.front() < scenario_.flows[pending[y].flow].route_roads.front();
    });
    for (const std::size_t k : by_first_road) pending[k].lane_draw = cityflow_random();
    first = end;
  }

  // Placed vehicles first (time 0), then flow vehicles in time order.
  for (std::uint32_t p = 0; p < scenario_.placed_vehicles.size(); ++p) {
    const spec::PlacedVehicleSpec& placed = scenario_.placed_vehicles[p];
    const std::uint32_t lane = lane_drivable(placed.route_roads.front(), placed.lane);
    const auto path = plan_path(placed.route_roads, lane, placed.route_loops);
    if (!path) {
      return Error{"scenario " + scenario_.name + ": placed vehicle " + std::to_string(p) +
                       ": its route has no lane path; expected connected lanes"};
    }
    Spawn spawn;
    spawn.time_ms = 0;
    spawn.flow = p;
    spawn.index_in_flow = 0;
    spawn.path = *path;
    spawn.type = vehicle_type(placed.vehicle);
    spawn.placed = true;
    spawn.placed_position_m = placed.position_m;
    spawn.placed_speed_mps = placed.speed_mps;
    model_.spawns.push_back(spawn);
  }
  std::vector<std::vector<std::uint32_t>> flow_paths(scenario_.flows.size());
  for (std::uint32_t f = 0; f < scenario_.flows.size(); ++f) {
    const spec::FlowSpec& flow = scenario_.flows[f];
    const std::vector<std::uint32_t>& roads = flow.route_roads;
    const std::uint32_t first_road = roads.front();
    for (std::uint32_t k = 0; k < network_.roads[first_road].lanes.size(); ++k) {
      const std::uint32_t lane = lane_drivable(first_road, k);
      if (roads.size() > 1 && !lane_leads_to(model_, lane, roads[1])) continue;
      if (const auto path = plan_path(roads, lane, false)) flow_paths[f].push_back(*path);
    }
    if (flow_paths[f].empty()) {
      return Error{flow_file + ": [" + std::to_string(f) + "].route: no sequence of lanes and lane links " +
                       "follows this route; expected lane links between each pair of consecutive roads"};
    }
  }
  for (const Pending& p : pending) {
    Spawn spawn;
    spawn.time_ms = p.time_ms;
    spawn.flow = p.flow;
    spawn.index_in_flow = p.k;
    if (options_.cityflow_version == CityflowVersion::v2019) {
      const std::vector<std::uint32_t>& roads = scenario_.flows[p.flow].route_roads;
      const auto path = plan_path(roads, lane_drivable(roads.front(), p.first_lane), false);
      if (!path) {
        return Error{flow_file + ": [" + std::to_string(p.flow) + "].route: no sequence of lanes and lane links " +
                         "follows this route from lane " + std::to_string(p.first_lane) + "; expected lane links " +
                         "between each pair of consecutive roads"};
      }
      spawn.path = *path;
    } else {
      const std::vector<std::uint32_t>& candidates = flow_paths[p.flow];
      // CityFlow's first lane: its draw modulo the number of lanes that lead on.
      const std::uint32_t pick = p.lane_draw % static_cast<std::uint32_t>(candidates.size());
      spawn.path = candidates[pick];
    }
    spawn.type = vehicle_type(scenario_.flows[p.flow].vehicle);
    spawn.priority = p.priority;
    model_.spawns.push_back(spawn);
  }
  if (model_.spawns.size() > options_.max_vehicles) {
    return Error{"scenario " + scenario_.name + ": " + std::to_string(model_.spawns.size()) +
                     " vehicles; expected at most the vehicle capacity " + std::to_string(options_.max_vehicles) +
                     " (--max-vehicles)"};
  }
  // Driver parameters: one set per vehicle type, or one per vehicle when they are spread.
  const bool per_vehicle = options_.driver == DriverKind::idm && options_.idm_spread > 0.0;
  if (per_vehicle) {
    for (std::uint32_t i = 0; i < model_.spawns.size(); ++i) {
      model_.spawns[i].driver_params = i;
      model_.driver_params.push_back(driver_params(model_.type_of(i), i));
    }
  } else {
    for (Spawn& spawn : model_.spawns) spawn.driver_params = spawn.type;
    for (std::uint32_t t = 0; t < model_.vehicle_types.size(); ++t) {
      model_.driver_params.push_back(driver_params(model_.vehicle_types[t], t));
    }
  }
  return std::nullopt;
}

std::optional<Error> Builder::build_cameras() {
  const CameraOptions& cameras = options_.cameras;
  std::vector<std::vector<CameraZone>> per_drivable(model_.drivables.size());
  if (cameras.kind == CameraOptions::Kind::signals) {
    constexpr double kFar = 75.0;
    constexpr double kNear = 30.0;
    for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
      const Drivable& d = model_.drivables[lane];
      if (d.out_link_count == 0 || model_.drivables[model_.out_links[d.first_out_link]].signal == kNone) continue;
      per_drivable[lane].push_back({lane, std::max(0.0, d.length_m - kFar), std::max(0.0, d.length_m - kNear)});
    }
  } else if (cameras.kind == CameraOptions::Kind::points) {
    for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
      const Drivable& d = model_.drivables[lane];
      for (const double at : cameras.points_m) {
        if (at <= d.length_m) per_drivable[lane].push_back({lane, at, d.length_m});
      }
    }
  }
  model_.camera_keep_probability =
      cameras.kind == CameraOptions::Kind::rate ? cameras.keep_probability : 0.0;
  model_.drivable_first_zone.clear();
  for (std::uint32_t d = 0; d < model_.drivables.size(); ++d) {
    model_.drivable_first_zone.push_back(static_cast<std::uint32_t>(model_.camera_zones.size()));
    model_.camera_zones.insert(model_.camera_zones.end(), per_drivable[d].begin(), per_drivable[d].end());
  }
  model_.drivable_first_zone.push_back(static_cast<std::uint32_t>(model_.camera_zones.size()));
  return std::nullopt;
}

std::optional<Error> Builder::check_capacity() {
  // Placed vehicles must fit on their lanes one behind the other with their minimum gaps.
  std::vector<double> needed(model_.drivables.size(), 0.0);
  std::vector<std::uint32_t> count(model_.drivables.size(), 0);
  for (const Spawn& spawn : model_.spawns) {
    if (!spawn.placed) continue;
    const std::uint32_t lane = model_.path_drivables[model_.paths[spawn.path].first];
    const VehicleType& type = model_.vehicle_types[spawn.type];
    needed[lane] += type.length_m + type.min_gap_m;
    ++count[lane];
  }
  for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
    if (count[lane] == 0 || needed[lane] <= model_.drivables[lane].length_m) continue;
    const double per_vehicle = needed[lane] / count[lane];
    return Error{"scenario " + scenario_.name + ": " + std::to_string(count[lane]) + " vehicles on lane " +
                     model_.drivables[lane].id + " need " + fmt(needed[lane]) + " m; expected at most " +
                     std::to_string(static_cast<long>(model_.drivables[lane].length_m / per_vehicle)) +
                     " vehicles, the capacity of its " + fmt(model_.drivables[lane].length_m) + " m"};
  }
  // Running vehicles never overlap, so each drivable holds at most length / shortest vehicle + 1 of them.
  double shortest = 0.0;
  for (const VehicleType& type : model_.vehicle_types) {
    if (shortest == 0.0 || type.length_m < shortest) shortest = type.length_m;
  }
  std::uint64_t network_capacity = 0;
  for (const Drivable& d : model_.drivables) {
    network_capacity += static_cast<std::uint64_t>(d.length_m / std::max(shortest, 0.1)) + 1;
  }
  model_.max_running = static_cast<std::uint32_t>(
      std::min<std::uint64_t>(network_capacity, model_.spawns.size()));
  return std::nullopt;
}

Expected<Model> Builder::build() {
  model_.interval_ms = scenario_.interval_ms;
  model_.duration_ms = options_.duration_ms;
  model_.seed = options_.seed.value_or(scenario_.seed);
  model_.driver = options_.driver;
  model_.cityflow_version = options_.cityflow_version;
  model_.dynamics = options_.dynamics;
  model_.external_signal_control = scenario_.external_signal_control;
  if (options_.substeps > 0) {
    model_.substeps = options_.substeps;
  } else {
    model_.substeps = options_.dynamics == DynamicsMode::ideal
                          ? 1u
                          : static_cast<std::uint32_t>(std::max<std::int64_t>(1, model_.interval_ms / 100));
  }
  if (model_.interval_ms <= 0 || options_.duration_ms < 0) {
    return Error{"scenario " + scenario_.name + ": interval " + std::to_string(model_.interval_ms) +
                     " ms, duration " + std::to_string(options_.duration_ms) +
                     " ms; expected a positive interval and a non-negative duration"};
  }
  // The lagged actuator a' = (u - a) / lag is stiff for long substeps: classic RK4 grows without bound past
  // h = 2.785 lag (where |R(-h / lag)| = 1), which SUNDIALS ends as "too much accuracy requested". Refused with a
  // margin (|R(-2.5)| = 0.65) rather than diverging.
  if (model_.dynamics == DynamicsMode::lagged) {
    const double substep_s = static_cast<double>(model_.interval_ms) / 1000.0 / model_.substeps;
    const double most_s = kStableLagMultiple * model_.lagged.actuator_lag_s;
    if (substep_s > most_s) {
      const auto fewest = static_cast<std::uint32_t>(std::ceil(static_cast<double>(model_.interval_ms) / 1000.0 / most_s));
      return Error{"--substeps " + std::to_string(model_.substeps) + ": substeps of " + fmt(substep_s) +
                   " s are beyond what RK4 integrates stably for the lagged dynamics (at most " +
                   fmt(kStableLagMultiple) + " x the actuator lag of " + fmt(model_.lagged.actuator_lag_s) + " s = " +
                   fmt(most_s) + " s); expected at least " + std::to_string(fewest) + " substeps per interval of " +
                   fmt(static_cast<double>(model_.interval_ms) / 1000.0) + " s, or 0 (automatic)"};
    }
  }
  if (auto error = build_lanes()) return *error;
  build_links();
  if (!bad_link_.empty()) return Error{roadnet_name(scenario_) + ": " + bad_link_};
  build_crosses();
  if (auto error = build_signals()) return *error;
  if (auto error = build_spawns()) return *error;
  if (auto error = build_cameras()) return *error;
  if (auto error = check_capacity()) return *error;
  if (options_.driver == DriverKind::replay) {
    if (options_.replay_first.size() != model_.spawns.size() + 1) {
      return Error{"scenario " + scenario_.name + ": the replay records " +
                       std::to_string(options_.replay_first.empty() ? 0 : options_.replay_first.size() - 1) +
                       " vehicles; expected " + std::to_string(model_.spawns.size())};
    }
    model_.replay_first = options_.replay_first;
    model_.replay_speeds = options_.replay_speeds;
  }
  return std::move(model_);
}

}  // namespace

Expected<CameraOptions> parse_camera_options(const std::string& text) {
  CameraOptions options;
  const auto refuse = [&] {
    return Error{"--cameras " + text + ": expected none, signals, points:A,B,... (metres) or rate:p (0 < p <= 1)"};
  };
  if (text == "none" || text.empty()) return options;
  if (text == "signals") {
    options.kind = CameraOptions::Kind::signals;
    return options;
  }
  const auto parse_number = [](const std::string& item, double* value) {
    if (item.empty()) return false;
    char* end = nullptr;
    *value = std::strtod(item.c_str(), &end);
    return end == item.c_str() + item.size() && std::isfinite(*value);
  };
  if (text.rfind("points:", 0) == 0) {
    options.kind = CameraOptions::Kind::points;
    std::string rest = text.substr(7);
    std::size_t start = 0;
    while (start <= rest.size()) {
      const std::size_t comma = rest.find(',', start);
      const std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      double at = 0.0;
      if (!parse_number(item, &at) || at < 0.0) return refuse();
      options.points_m.push_back(at);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return options;
  }
  if (text.rfind("rate:", 0) == 0) {
    options.kind = CameraOptions::Kind::rate;
    if (!parse_number(text.substr(5), &options.keep_probability) || options.keep_probability <= 0.0 ||
        options.keep_probability > 1.0) {
      return refuse();
    }
    return options;
  }
  return refuse();
}

Expected<Model> build_model(const spec::ScenarioSpec& scenario, const ModelOptions& options) {
  return Builder(scenario, options).build();
}

}  // namespace kernel
