// Simulator: steps a State of one Model through the six stages of DESIGN.md section 3 (spawn, sense, decide,
// integrate, resolve, observe). It owns only scratch memory and the integrator, all allocated when it is built, so
// step() never allocates. Any State of the same Model can be stepped by it; the State alone carries the run.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "kernel/driver.hpp"
#include "kernel/model.hpp"
#include "kernel/observation.hpp"
#include "kernel/policy_input.hpp"
#include "kernel/state.hpp"

namespace kernel {

class Integrator;

// Refuses a run in which a driver gave a NaN or infinite next speed (StateCounters::non_finite_speeds), naming how
// many, and the first one's vehicle (spawn ordinal) and time; the caller prefixes the model's file.
Expected<void> check_finite_speeds(const Model& model, const StateCounters& counters);

// The step pipeline of one Model.
class Simulator {
 public:
  // Prepares scratch memory and the integrator for `model` (which must outlive the simulator); this is where the
  // integrator's first step, the one that allocates, is taken.
  explicit Simulator(const Model& model);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Advances `state` by one control interval, reporting points and exits to `sink` (may be null). The policy
  // driver needs set_policy first.
  void step(State& state, ObservationSink* sink);

  // The network, mode and sampling seed the policy driver uses from the next step on. Checks the network's shape
  // (kernel/policy_input.hpp); grows the inference scratch only for a network wider than any before, so a
  // training loop that changes only the weights allocates nothing after its first call. A float32 network's
  // weights are also copied by input (nn::with_weights_by_input) here, so new weights need a new call.
  Expected<void> set_policy(const PolicyInput& policy);

  // The model being simulated.
  const Model& model() const { return model_; }

 private:
  void spawn(State& state);
  void sense(State& state);
  void apply_2019_leaders(const State& state);
  // CityFlow's leader search beyond vehicle i's drivable d: sets leader_[i] and gap_[i] (kNone when none in reach).
  void look_ahead(const State& state, std::uint32_t i, std::uint32_t d);
  void notify_crosses(const State& state);
  void find_yield_points(State& state);
  void decide(State& state);
  void integrate(State& state);
  void assemble_points(const State& state);
  void resolve(State& state, ObservationSink* sink);
  void order_guard(State& state);
  void observe(const State& state, ObservationSink* sink);
  void advance_signals(State& state) const;

  const Model& model_;
  std::unique_ptr<Integrator> integrator_;
  // Scratch, per running vehicle (dense index of the state being stepped):
  std::vector<std::uint32_t> leader_;
  std::vector<double> gap_;
  std::vector<std::uint32_t> next_drivable_;
  std::vector<double> stop_distance_;
  std::vector<double> yield_distance_;
  std::vector<std::uint8_t> near_junction_;
  std::vector<std::uint8_t> holds_at_line_;
  std::vector<std::uint8_t> green_;
  std::vector<double> next_speed_;
  std::vector<double> cityflow_speed_;  // the cityflow driver's decisions, for Model::cityflow_cap and teacher forcing
  std::vector<double> control_;
  std::vector<std::uint32_t> new_blocker_;
  std::vector<double> start_route_;
  std::vector<double> start_on_drivable_;
  std::vector<std::uint8_t> removed_;
  std::vector<std::uint32_t> remap_;
  std::vector<std::pair<double, std::uint32_t>> moved_;  // (new position, dense index), then sorted
  std::vector<std::uint32_t> sense_order_;
  std::vector<std::uint32_t> guard_drivables_;  // drivables the order guard looks at this step
  std::vector<std::uint8_t> guard_marked_;      // per drivable: already in guard_drivables_
  std::vector<std::uint32_t> crosses_touched_;
  std::vector<std::uint32_t> links_to_notify_;  // lane links that may notify crosses this step
  std::vector<std::uint8_t>
      link_marked_;  // per drivable: already in links_to_notify_           // cross slots notified this step, to clear
                     // next step               // dense indices, drivable by drivable, front to back
  // Scratch, per cross and side:
  std::vector<std::uint32_t> cross_vehicle_;
  std::vector<double> cross_distance_;
  // CityFlow 2019 only: the previous step's notices as dense indices, and spawn ordinal -> dense index.
  std::vector<std::uint32_t> stale_vehicle_;
  std::vector<double> stale_distance_;
  std::vector<std::uint32_t> dense_of_ordinal_;
  std::vector<std::uint32_t> guard_leader_;  // the vehicle really ahead, for the collision guard
  std::vector<double> guard_gap_;
  // The policy driver's input and batch buffers.
  std::vector<float> policy_floats_;
  std::vector<float> policy_weights_by_input_;  // a float32 network's weights by input (nn::with_weights_by_input)
  std::vector<std::int16_t> policy_fixed_;
  PolicyWorkspace policy_;
  std::vector<DensePoint> points_;
  std::uint32_t points_count_ = 0;
};

}  // namespace kernel
