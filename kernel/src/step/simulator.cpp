// The Simulator's construction, its step order, and stage 1 (spawn) plus the signal clock.
#include "kernel/simulator.hpp"

#include <algorithm>
#include <limits>

#include "dynamics/integrator.hpp"
#include "hal/fatal.hpp"
#include "kernel/observation_features.hpp"
#include "nn/mlp.hpp"
#include "step/lane_lists.hpp"
#include "step/path_walk.hpp"

namespace kernel {

Simulator::Simulator(const Model& model)
    : model_(model), integrator_(std::make_unique<Integrator>(model, model.max_running)) {
  const std::size_t n = std::max<std::size_t>(1, model.max_running);
  leader_.assign(n, kNone);
  gap_.assign(n, 0.0);
  next_drivable_.assign(n, kNone);
  stop_distance_.assign(n, 0.0);
  yield_distance_.assign(n, 0.0);
  near_junction_.assign(n, 0);
  holds_at_line_.assign(n, 0);
  green_.assign(n, 0);
  next_speed_.assign(n, 0.0);
  if (model.cityflow_cap || model.policy_teacher_forced) cityflow_speed_.assign(n, 0.0);
  control_.assign(n, 0.0);
  new_blocker_.assign(n, kNone);
  start_route_.assign(n, 0.0);
  start_on_drivable_.assign(n, 0.0);
  removed_.assign(n, 0);
  remap_.assign(n, kNone);
  moved_.reserve(n);
  sense_order_.reserve(n);
  guard_drivables_.reserve(model.drivables.size());
  guard_marked_.assign(model.drivables.size(), 0);
  crosses_touched_.reserve(2 * model.crosses.size());
  links_to_notify_.reserve(model.drivables.size());
  link_marked_.assign(model.drivables.size(), 0);
  cross_vehicle_.assign(2 * model.crosses.size(), kNone);
  cross_distance_.assign(2 * model.crosses.size(), 0.0);
  if (model.rules.sense.paper_leaders || model.rules.sense.previous_step_notices) {
    stale_vehicle_.assign(2 * model.crosses.size(), kNone);
    stale_distance_.assign(2 * model.crosses.size(), 0.0);
    dense_of_ordinal_.assign(model.spawns.size(), kNone);
    guard_leader_.assign(n, kNone);
    guard_gap_.assign(n, 0.0);
  }
  points_.assign(n, DensePoint{});
}

Expected<void> Simulator::set_policy(const PolicyInput& policy) {
  if (Expected<void> fits = check_policy_network(policy.network); !fits.ok()) return fits;
  const auto n = static_cast<std::uint32_t>(std::max<std::size_t>(1, model_.max_running));
  const std::size_t scratch = policy.network.format == nn::NumberFormat::float32
                                  ? nn::scratch_elements(policy.network.mlp_f32(), n)
                                  : nn::scratch_elements(policy.network.mlp_q16(), n);
  const std::size_t elements = static_cast<std::size_t>(n) * (kFeatureCount + 2) + scratch;
  if (policy_floats_.size() < elements) {
    policy_floats_.assign(elements, 0.0f);
    policy_fixed_.assign(elements, 0);
  }
  policy_.input = policy;
  if (policy.network.format == nn::NumberFormat::float32) {
    // The weights by input let the network take a lone vehicle with its outputs in SIMD lanes (same results).
    policy_weights_by_input_.resize(nn::weights_by_input_elements(policy.network.mlp_f32()));
    nn::with_weights_by_input(policy.network.mlp_f32(), policy_weights_by_input_.data(), policy_.input.network.f32);
  }
  policy_.ready = true;
  policy_.features = policy_floats_.data();
  policy_.outputs = policy_.features + static_cast<std::size_t>(n) * kFeatureCount;
  policy_.scratch = policy_.outputs + 2 * static_cast<std::size_t>(n);
  policy_.features_q12 = policy_fixed_.data();
  policy_.outputs_q12 = policy_.features_q12 + static_cast<std::size_t>(n) * kFeatureCount;
  policy_.scratch_q12 = policy_.outputs_q12 + 2 * static_cast<std::size_t>(n);
  return {};
}

Simulator::~Simulator() = default;

void Simulator::step(State& state, ObservationSink* sink) {
  IMIN_ASSERT(model_.driver != DriverKind::policy || policy_.ready, "the policy driver needs set_policy before step");
  state.counters().lifetime_change_floor = state.counters().next_spawn;
  spawn(state);
  sense(state);
  if (sink != nullptr || model_.driver == DriverKind::policy) assemble_points(state);
  decide(state);
  integrate(state);
  resolve(state, sink);
  observe(state, sink);
}

namespace {

// Makes spawn `ordinal` a running vehicle at route distance `route_m` and speed `speed_mps`; returns its index.
std::uint32_t start_running(const Model& model, State& state, std::uint32_t ordinal, double route_m, double speed_mps) {
  StateCounters& counters = state.counters();
  IMIN_ASSERT(counters.running < state.capacity(), "running vehicles exceed the capacity");
  const std::uint32_t i = counters.running++;
  const Spawn& spawn = model.spawns[ordinal];
  const std::uint32_t path = spawn.path;
  state.ordinal()[i] = ordinal;
  state.path()[i] = path;
  state.cursor()[i] = 0;
  state.drivable()[i] = model.path_drivables[model.paths[path].first];
  state.drivable_start_m()[i] = 0.0;
  state.on_drivable_m()[i] = route_m;
  state.route_m()[i] = route_m;
  state.speed_mps()[i] = speed_mps;
  state.accel_mps2()[i] = 0.0;
  state.blocker()[i] = kNone;
  state.link_entry_tick()[i] = std::numeric_limits<std::int64_t>::max();
  state.steps_run()[i] = 0;
  state.previous_route_m()[i] = -std::numeric_limits<double>::infinity();
  state.status()[ordinal] = VehicleStatus::running;
  state.entry_ms()[ordinal] = counters.tick * model.interval_ms;
  counters.lifetime_change_floor = std::min(counters.lifetime_change_floor, ordinal);
  ++counters.entered;
  return i;
}

}  // namespace

void Simulator::spawn(State& state) {
  StateCounters& counters = state.counters();
  const std::int64_t now = counters.tick * model_.interval_ms;
  if (!model_.plan_phase_by_second.empty()) {
    const std::size_t row =
        std::min<std::size_t>(static_cast<std::size_t>(now / 1000), model_.plan_phase_by_second.size() - 1);
    for (std::uint32_t s = 0; s < model_.signals.size(); ++s) {
      const std::uint32_t column = model_.signals[s].plan_column;
      if (column != kNone) state.phase()[s] = model_.plan_phase_by_second[row][column];
    }
  }
  while (counters.next_spawn < model_.spawns.size() && model_.spawns[counters.next_spawn].time_ms <= now) {
    const std::uint32_t ordinal = counters.next_spawn++;
    const Spawn& spawn = model_.spawns[ordinal];
    if (spawn.placed) {
      const std::uint32_t i = start_running(model_, state, ordinal, spawn.placed_position_m, spawn.placed_speed_mps);
      insert_by_position(state, state.drivable()[i], i);
      continue;
    }
    const std::uint32_t lane = model_.path_drivables[model_.paths[spawn.path].first];
    if (!state.first_leader().empty()) {
      const std::uint32_t last = state.tail()[lane];
      state.first_leader()[ordinal] = last == kNone ? kNone : state.ordinal()[last];
    }
    if (state.wait_tail()[lane] == kNone) {
      state.wait_head()[lane] = ordinal;
    } else {
      state.wait_next()[state.wait_tail()[lane]] = ordinal;
      counters.lifetime_change_floor = std::min(counters.lifetime_change_floor, state.wait_tail()[lane]);
    }
    state.wait_tail()[lane] = ordinal;
    state.status()[ordinal] = VehicleStatus::waiting;
    counters.lifetime_change_floor = std::min(counters.lifetime_change_floor, ordinal);
    ++counters.waiting;
  }
  // CityFlow's rule: per lane, the first waiting vehicle enters if the lane's last vehicle has moved more than
  // its own length plus the newcomer's minimum gap from the lane start (the 2019 build: plus the newcomer's own
  // length); at most one per lane per step.
  const bool entry_2019 = model_.rules.spawns.room_of_own_length;
  for (std::uint32_t lane = 0; lane < model_.lane_count; ++lane) {
    const std::uint32_t ordinal = state.wait_head()[lane];
    if (ordinal == kNone) continue;
    const std::uint32_t last = state.tail()[lane];
    if (last != kNone) {
      const double last_length = model_.type_of(state.ordinal()[last]).length_m;
      const VehicleType& newcomer = model_.type_of(ordinal);
      const double room = entry_2019 ? newcomer.length_m : newcomer.min_gap_m;
      if (!(state.position_m(last) > last_length + room)) continue;
    }
    state.wait_head()[lane] = state.wait_next()[ordinal];
    if (state.wait_head()[lane] == kNone) state.wait_tail()[lane] = kNone;
    --counters.waiting;
    const std::uint32_t i = start_running(model_, state, ordinal, 0.0, 0.0);
    append_to(state, lane, i);
  }
}

void Simulator::advance_signals(State& state) const {
  if (model_.external_signal_control) return;
  for (std::uint32_t s = 0; s < model_.signals.size(); ++s) {
    const Signal& signal = model_.signals[s];
    if (signal.plan_column != kNone) continue;
    std::int64_t left = state.phase_left_ms()[s] - model_.interval_ms;
    std::uint32_t phase = state.phase()[s];
    while (left <= 0) {
      phase = (phase + 1) % signal.phase_count;
      left += model_.phases[signal.first_phase + phase].duration_ms;
    }
    state.phase()[s] = phase;
    state.phase_left_ms()[s] = left;
  }
}

}  // namespace kernel
