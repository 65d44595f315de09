// Model: the immutable description of one simulation, compiled once from a ScenarioSpec by build_model. Every size
// the run phase needs is known here, so stepping never allocates. Plain data, indices instead of pointers.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "kernel/cityflow_rules.hpp"
#include "kernel/driver_kind.hpp"
#include "kernel/spec/flow_spec.hpp"
#include "kernel/spec/network_spec.hpp"

namespace kernel {

// "No such element" for every index field of the Model and the State.
inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Whether a drivable is a lane of a road or a lane link through an intersection.
enum class DrivableKind : std::uint8_t { lane, lane_link };

// A stretch a vehicle can be on: a lane, or a lane link joining two lanes inside an intersection.
struct Drivable {
  std::string id;  // CityFlow's: `<road>_<lane>` or `<start lane>_TO_<end lane>`
  DrivableKind kind = DrivableKind::lane;
  double length_m = 0.0;
  double max_speed_mps = 0.0;        // lane speed limit; lane links have none (CityFlow: 10000)
  std::uint32_t road = kNone;        // lanes: the road; links: kNone
  std::uint32_t lane_index = 0;      // lanes: index within the road (0 innermost)
  std::uint32_t first_out_link = 0;  // lanes: range of Model::out_links, the links leaving this lane
  std::uint32_t out_link_count = 0;
  // Lane links only:
  spec::TurnKind turn = spec::TurnKind::go_straight;
  std::uint32_t start_lane = kNone;  // drivable index of the lane it leaves
  std::uint32_t end_lane = kNone;    // drivable index of the lane it enters
  std::uint32_t signal = kNone;      // index into Model::signals, kNone when the intersection has no light
  std::uint32_t road_link = 0;       // index of its road link within the intersection (phases list these)
  std::uint32_t first_cross = 0;     // range of Model::link_crosses, sorted by distance along this link
  std::uint32_t cross_count = 0;
};

// A conflict point of two lane links of one intersection, at distance_m[k] along link[k].
struct Cross {
  std::uint32_t link[2] = {kNone, kNone};
  double distance_m[2] = {0.0, 0.0};
};

// A traffic light: its phases are Model::phases[first_phase, first_phase + phase_count); each phase's green road
// links are the bytes Model::phase_green[phase * road_link_count ...].
struct Signal {
  std::uint32_t intersection = 0;
  std::uint32_t first_phase = 0;
  std::uint32_t phase_count = 0;
  std::uint32_t road_link_count = 0;
  std::uint32_t first_green = 0;      // offset of phase 0's row in Model::phase_green
  std::uint32_t plan_column = kNone;  // column of the signal plan that drives it, kNone for fixed time
};

// A signal phase: duration in integer milliseconds.
struct Phase {
  std::int64_t duration_ms = 0;
};

// A planned path: Model::path_drivables[first, first + count), with the route distance at which each begins in
// Model::path_start_m. A looping path (the ring) starts again at its first drivable after its last one.
struct Path {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  bool loops = false;
};

// A vehicle type: CityFlow's nine vehicle fields (SI units) plus the two CityFlow fixes for every vehicle.
struct VehicleType : spec::VehicleTypeSpec {
  double turn_speed_mps = 8.3333;  // speed cap before a turning lane link
  double yield_distance_m = 5.0;   // how far before a conflict point a yielding vehicle stops
};

// One vehicle the scenario creates: when, which flow (or placement), the lane path it drives, its parameters.
struct Spawn {
  std::int64_t time_ms = 0;
  std::uint32_t flow = 0;           // index into the flows (or placements, when placed)
  std::uint32_t index_in_flow = 0;  // k of CityFlow's id `flow_<flow>_<k>`
  std::uint32_t path = 0;           // index into Model::paths (the first lane is chosen at build time)
  std::uint32_t type = 0;           // index into Model::vehicle_types
  std::uint32_t driver_params = 0;  // index into Model::driver_params
  std::int32_t priority = 0;        // CityFlow's random priority, the last tie-break at conflict points
  bool placed = false;              // a vehicle standing on the network at time 0 (the ring), not a flow vehicle
  double placed_position_m = 0.0;   // placed only: route distance on its path
  double placed_speed_mps = 0.0;
};

// A camera zone: a stretch [from_m, to_m] of one drivable; a vehicle is sighted once per zone it passes.
struct CameraZone {
  std::uint32_t drivable = 0;
  double from_m = 0.0;
  double to_m = 0.0;
};

// How vehicle dynamics are integrated over one control interval.
enum class DynamicsMode : std::uint8_t {
  ideal,   // speed moves linearly to the decided speed: CityFlow's trapezoid position update, to round-off
  lagged,  // first-order actuator lag towards the decided acceleration, with rolling and air resistance
};

// Parameters of the lagged dynamics.
struct LaggedDynamics {
  double actuator_lag_s = 0.5;           // time constant of the acceleration response
  double rolling_resistance_mps2 = 0.1;  // c_rr * g
  double air_drag_per_m = 3.0e-4;        // 0.5 rho c_d A / m, in 1/m
};

// The immutable simulation description.
struct Model {
  std::int64_t interval_ms = 1000;
  std::int64_t duration_ms = 0;  // the run length the spawn schedule was built for
  std::uint64_t seed = 0;
  DriverKind driver = DriverKind::cityflow;
  CityflowVersion cityflow_version = CityflowVersion::current;
  CityflowRules rules;  // what that version changes, by stage (cityflow_rules.hpp)
  DynamicsMode dynamics = DynamicsMode::ideal;
  LaggedDynamics lagged;
  std::uint32_t substeps = 1;  // integrator steps per control interval
  bool external_signal_control = false;
  // The policy driver keeps to red or blocked stop lines and to yield points as every other driver does: a decision
  // that would carry a vehicle past one becomes the stop before it (issue 27; off: the policy drives freely, only
  // the collision guard holding it).
  bool policy_stop_lines = false;
  // The paper's released test (issue 28): the speed every driver executes is the smaller of its own and the
  // `cityflow` driver's (under this model's CityFlow rules), as `imitation/base/policy_test.py` caps every method
  // (the policy, BC, the calibrated Krauss model) by CityFlow's `next_speed_est`. Off: the driver's speed.
  bool cityflow_cap = false;
  // The paper's released training (issue 28): the policy driver executes the `cityflow` driver's speed and records
  // the policy's own action (teacher forcing: the rollouts are the expert's trajectories). Off: the policy drives.
  bool policy_teacher_forced = false;

  std::vector<std::string> road_ids;
  std::vector<Drivable> drivables;       // lanes first (road by road), then lane links
  std::uint32_t lane_count = 0;          // drivables[0, lane_count) are lanes
  std::vector<std::uint32_t> out_links;  // per lane: the links leaving it (drivable indices)
  std::vector<Cross> crosses;
  std::vector<std::uint32_t> link_crosses;  // per link: indices into crosses, by distance along the link
  std::vector<Signal> signals;
  std::vector<Phase> phases;
  std::vector<std::uint8_t> phase_green;                         // 1 where a phase lets a road link go
  std::vector<std::string> signal_ids;                           // the intersection id of each signal
  std::vector<std::vector<std::uint32_t>> plan_phase_by_second;  // signal plan rows, columns = plan_column

  std::vector<Path> paths;
  std::vector<std::uint32_t> path_drivables;
  std::vector<double> path_start_m;

  std::vector<VehicleType> vehicle_types;
  std::vector<DriverParams> driver_params;
  std::vector<Spawn> spawns;  // sorted by time, then flow order: ordinal = index here

  std::vector<CameraZone> camera_zones;
  std::vector<std::uint32_t> drivable_first_zone;  // per drivable + 1 sentinel: range into camera_zones
  double camera_keep_probability = 0.0;            // rate:p cameras: each dense point kept with this probability

  std::vector<std::uint32_t> replay_first;  // replay driver: per spawn + sentinel, into replay_speeds
  std::vector<double> replay_speeds;        // recorded next speeds, m/s, one per running step of each vehicle

  std::uint32_t max_running = 0;  // capacity: vehicles that can be on the network at once

  // The vehicle type of spawn `ordinal`.
  const VehicleType& type_of(std::uint32_t ordinal) const { return vehicle_types[spawns[ordinal].type]; }

  // Whether drivable d is a lane link.
  bool is_link(std::uint32_t d) const { return d >= lane_count; }
};

}  // namespace kernel
