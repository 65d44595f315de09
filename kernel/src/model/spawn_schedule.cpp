// The spawn schedule (DESIGN.md section 3): every vehicle of the flows at the times CityFlow's flow clocks make
// them, with CityFlow's random draws in CityFlow's order (the rules of the Model's version, cityflow_rules.hpp),
// placed vehicles first, each on its lane path, with its driver parameters.
#include <algorithm>
#include <set>

#include "kernel/random/mt19937.hpp"
#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "model/builder.hpp"

namespace kernel::model_build {
namespace {

// Random streams the build phase draws from (the run phase uses others, see state.hpp).
constexpr std::uint64_t kDriverSpreadStream = 0x53505244;  // "SPRD": per-vehicle IDM parameters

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

// The flow file's name in messages.
std::string flow_file_of(const spec::ScenarioSpec& scenario) {
  return scenario.flow_path.empty() ? "scenario " + scenario.name : scenario.flow_path;
}

}  // namespace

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

std::optional<Error> Builder::flow_vehicles(std::vector<Pending>* out) const {
  const std::int64_t dt = model_.interval_ms;
  const std::int64_t steps = model_.duration_ms / dt;
  std::vector<Pending>& pending = *out;
  const std::string flow_file = flow_file_of(scenario_);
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
  return std::nullopt;
}

void Builder::draw_shuffled_first_lanes(std::vector<Pending>& pending) const {
  random::Mt19937 cityflow_random(static_cast<std::uint32_t>(model_.seed));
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

void Builder::draw_lanes_by_step(std::vector<Pending>& pending) const {
  random::Mt19937 cityflow_random(static_cast<std::uint32_t>(model_.seed));
  std::vector<std::size_t> by_first_road;
  for (std::size_t first = 0; first < pending.size();) {
    std::size_t end = first;
    while (end < pending.size() && pending[end].time_ms == pending[first].time_ms) ++end;
    for (std::size_t k = first; k < end; ++k) {
      pending[k].priority = static_cast<std::int32_t>(cityflow_random());
      cityflow_random();  // CityFlow's worker-thread pick
    }
    by_first_road.clear();
    for (std::size_t k = first; k < end; ++k) by_first_road.push_back(k);
    std::stable_sort(by_first_road.begin(), by_first_road.end(), [&](std::size_t x, std::size_t y) {
      return scenario_.flows[pending[x].flow].route_roads.front() <
             scenario_.flows[pending[y].flow].route_roads.front();
    });
    for (const std::size_t k : by_first_road) pending[k].lane_draw = cityflow_random();
    first = end;
  }
}

std::optional<Error> Builder::add_placed_spawns() {
  // Placed vehicles come first (time 0), then flow vehicles in time order.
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
  return std::nullopt;
}

std::optional<Error> Builder::add_flow_spawns(const std::vector<Pending>& pending) {
  const std::string flow_file = flow_file_of(scenario_);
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
    if (model_.rules.spawns.shuffled_first_lane) {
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
  return std::nullopt;
}

void Builder::assign_driver_params() {
  // One set per vehicle type, or one per vehicle when they are spread.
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
}

std::optional<Error> Builder::build_spawns() {
  std::vector<Pending> pending;
  if (auto error = flow_vehicles(&pending)) return error;
  // CityFlow's draws come from one mt19937 seeded with the scenario seed, in the order of the version's rules.
  if (model_.rules.spawns.shuffled_first_lane) {
    draw_shuffled_first_lanes(pending);
  } else {
    draw_lanes_by_step(pending);
  }
  if (auto error = add_placed_spawns()) return error;
  if (auto error = add_flow_spawns(pending)) return error;
  assign_driver_params();
  return std::nullopt;
}

}  // namespace kernel::model_build
