// Stages 3 and 4, decide and integrate: the driver model picks every vehicle's next speed; that speed becomes a
// motion over the interval: CityFlow's (speed linear in time, or braking to rest inside it) in closed form, or, for
// the lagged dynamics, SUNDIALS's integration of the engine's response. The dense points of the step are assembled
// here, while the start-of-step state is at hand.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "drivers/drivers.hpp"
#include "dynamics/integrator.hpp"
#include "kernel/random/samplers.hpp"
#include "kernel/random/vehicle_stream.hpp"
#include "kernel/simulator.hpp"
#include "step/path_walk.hpp"

namespace kernel {
namespace {

constexpr double kNoLeaderSpeed = 20.0;  // the paper's sentinels for "no leader"
constexpr double kNoLeaderGap = 1000.0;

}  // namespace

void Simulator::decide(State& state) {
  const Sensed sensed{leader_,         gap_,           next_drivable_, stop_distance_, green_,
                      yield_distance_, near_junction_, holds_at_line_};
  const std::uint32_t n = state.counters().running;
  policy_.points = std::span<DensePoint>(points_.data(), n);
  const DecideContext context{model_, state, sensed, static_cast<double>(model_.interval_ms) / 1000.0, &policy_};
  driver_for(model_.driver).decide(context, std::span<double>(next_speed_.data(), n));
  if (model_.cityflow_cap || model_.policy_teacher_forced) {
    // The paper's released test: no faster than CityFlow's own model would drive from here (its stop within the
    // step, -1, included). Its released training: CityFlow's speed, whatever the driver decided (the points keep the
    // policy's action).
    const DecideContext plain{model_, state, sensed, context.interval_s, nullptr};
    cityflow_driver().decide(plain, std::span<double>(cityflow_speed_.data(), n));
    for (std::uint32_t i = 0; i < n; ++i) {
      if (std::isnan(next_speed_[i])) continue;  // a diverged network is refused either way
      next_speed_[i] = model_.policy_teacher_forced ? cityflow_speed_[i] : std::min(next_speed_[i], cityflow_speed_[i]);
    }
  }
  // A diverged network's NaN must not reach the integrator: the vehicle stops and the run is marked unusable.
  StateCounters& counters = state.counters();
  for (std::uint32_t i = 0; i < n; ++i) {
    if (std::isfinite(next_speed_[i])) continue;
    next_speed_[i] = 0.0;
    if (counters.non_finite_speeds++ == 0) {
      counters.first_non_finite_tick = counters.tick;
      counters.first_non_finite_ordinal = state.ordinal()[i];
    }
  }
}

Expected<void> check_finite_speeds(const Model& model, const StateCounters& counters) {
  if (counters.non_finite_speeds == 0) return {};
  const std::int64_t ms = counters.first_non_finite_tick * model.interval_ms;
  return Error{"the driver gave " + std::to_string(counters.non_finite_speeds) +
               " NaN or infinite next speeds (the first to vehicle " +
               std::to_string(counters.first_non_finite_ordinal) +
               " of the spawn schedule at t = " + std::to_string(ms / 1000) + "." + std::to_string(ms % 1000 / 100) +
               " s); a network that produces them cannot drive"};
}

void Simulator::integrate(State& state) {
  const std::uint32_t n = state.counters().running;
  const double dt = static_cast<double>(model_.interval_ms) / 1000.0;
  const std::int64_t now = state.counters().tick * model_.interval_ms;
  std::span<double> route = state.route_m();
  std::span<double> on_drivable = state.on_drivable_m();
  std::span<double> speed = state.speed_mps();
  for (std::uint32_t i = 0; i < n; ++i) {
    start_route_[i] = route[i];
    start_on_drivable_[i] = on_drivable[i];
  }
  if (model_.dynamics == DynamicsMode::ideal) {
    // The route distance is always the drivable's start plus the position on it (as a trajectory file's reader
    // rebuilds it). CityFlow's motion, in CityFlow's arithmetic (engine.cpp, updateAction; vehicle.cpp,
    // setDeltaDistance): the speed becomes the decision and the vehicle moves (v + v') dt / 2, or brakes to rest inside
    // the interval at its maximum deceleration and moves v^2 / (2 b); the displacement is added to the distance on the
    // drivable as it is to the route distance. No integrator: the motion is known in closed form (the acceleration is
    // the interval's mean, which is the trapezoid's constant one).
    for (std::uint32_t i = 0; i < n; ++i) {
      const double v = speed[i];
      double target = next_speed_[i];
      double distance = 0.0;
      if (target < 0.0) {
        target = 0.0;
        distance = 0.5 * v * v / model_.type_of(state.ordinal()[i]).max_decel_mps2;
      } else {
        distance = (v + target) * dt / 2.0;
      }
      next_speed_[i] = target;
      on_drivable[i] = distance + on_drivable[i];
      route[i] = state.drivable_start_m()[i] + on_drivable[i];
      speed[i] = target;
      state.accel_mps2()[i] = (target - v) / dt;
    }
    return;
  }
  // The lagged dynamics: the commanded acceleration through the engine's lag, integrated by SUNDIALS.
  for (std::uint32_t i = 0; i < n; ++i) {
    double target = next_speed_[i];
    if (target < 0.0) target = 0.0;
    next_speed_[i] = target;
    control_[i] = (target - speed[i]) / dt;
  }
  integrator_->advance(state.dynamics(), n, control_, static_cast<double>(now) / 1000.0);
  for (std::uint32_t i = 0; i < n; ++i) {
    on_drivable[i] = (route[i] - start_route_[i]) + on_drivable[i];
    route[i] = state.drivable_start_m()[i] + on_drivable[i];
  }
}

void Simulator::assemble_points(const State& state) {
  const std::uint32_t n = state.counters().running;
  const std::int64_t now = state.counters().tick * model_.interval_ms;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double v = state.speed_mps()[i];
    // The dense point of this vehicle at the start of the step.
    DensePoint& point = points_[i];
    const std::uint32_t d = state.drivable()[i];
    const Drivable& on = model_.drivables[d];
    point.ordinal = state.ordinal()[i];
    point.time_ms = now;
    point.drivable = d;
    point.route_m = state.route_m()[i];
    point.speed_mps = v;
    point.position_m = state.position_m(i);
    point.max_speed_mps = on.max_speed_mps;
    const Path& path = model_.paths[state.path()[i]];
    point.exit_lane = !path.loops && next_drivable_[i] == kNone;
    point.distance_to_signal_m = on.length_m - point.position_m;
    point.green = green_[i] != 0;
    point.has_leader = leader_[i] != kNone && leader_[i] != i;
    point.leader_speed_mps = point.has_leader ? state.speed_mps()[leader_[i]] : kNoLeaderSpeed;
    point.gap_m = point.has_leader ? gap_[i] : kNoLeaderGap;
    // Cameras: the first point always; a zone when the vehicle entered it since its previous point; or a coin.
    bool sighted = state.steps_run()[i] == 0;
    const double start = state.drivable_start_m()[i];
    for (std::uint32_t z = model_.drivable_first_zone[d]; z < model_.drivable_first_zone[d + 1] && !sighted; ++z) {
      const CameraZone& zone = model_.camera_zones[z];
      sighted = point.position_m >= zone.from_m && point.position_m <= zone.to_m &&
                state.previous_route_m()[i] < start + zone.from_m;
    }
    if (!sighted && model_.camera_keep_probability > 0.0) {
      random::RandomStream coin = random::vehicle_stream(model_.seed, random::VehiclePurpose::camera_rate,
                                                         point.ordinal, state.counters().tick);
      sighted = random::uniform01(coin) < model_.camera_keep_probability;
    }
    point.sighted = sighted;
    point.end = TrajectoryEnd::none;  // resolve says whether the step ends the trajectory
    point.features = nullptr;         // the policy driver fills in its decision
    point.action = std::numeric_limits<double>::quiet_NaN();
    point.alpha = 0.0;
    point.beta = 0.0;
  }
}

}  // namespace kernel
