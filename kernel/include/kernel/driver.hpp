// Driver: the one interface every driver model implements. Given what the sense stage found (from the state as
// committed at the end of the previous step), it returns each running vehicle's speed for the end of the
// interval; a negative value means "stop within the interval" (the vehicle then brakes to rest at its maximum
// deceleration, as CityFlow does).
#pragma once

#include <cstdint>
#include <span>

#include "kernel/driver_kind.hpp"
#include "kernel/model.hpp"
#include "kernel/observation.hpp"
#include "kernel/policy_input.hpp"
#include "kernel/state.hpp"
#include "nn/model_file.hpp"

namespace kernel {

// What the sense stage found for every running vehicle (dense index), read-only for drivers.
struct Sensed {
  std::span<const std::uint32_t> leader;         // dense index of the vehicle ahead along the path, kNone if none
  std::span<const double> gap_m;                 // from my front to the leader's back, metres
  std::span<const std::uint32_t> next_drivable;  // the drivable after the current one on the path, kNone at the end
  std::span<const double> stop_distance_m;       // to a stop line I must stop at (red, or exit blocked); +inf if none
  std::span<const std::uint8_t> green;           // my next movement is allowed now
  std::span<const double> yield_distance_m;      // to where I must wait for a conflicting vehicle; +inf if nowhere
  std::span<const std::uint8_t> near_junction;   // on a lane link, or within the approach distance of the next one
  std::span<const std::uint8_t> holds_at_line;   // near a stop line it must stop at, and able to stop there
};

// The policy driver's network and the scratch its batched inference uses (owned by the Simulator).
struct PolicyWorkspace {
  PolicyInput input;             // from Simulator::set_policy
  bool ready = false;            // set_policy has been called
  std::span<DensePoint> points;  // this step's points (start of the step); the driver adds its decisions
  float* features = nullptr;     // running x kFeatureCount
  float* outputs = nullptr;      // running x 2
  float* scratch = nullptr;      // nn::scratch_elements(float network, running)
  std::int16_t* features_q12 = nullptr;
  std::int16_t* outputs_q12 = nullptr;
  std::int16_t* scratch_q12 = nullptr;
};

// Everything a driver may read.
struct DecideContext {
  const Model& model;
  const State& state;
  const Sensed& sensed;
  double interval_s;
  PolicyWorkspace* policy = nullptr;  // only for the policy driver
};

// A driver model.
class Driver {
 public:
  virtual ~Driver() = default;
  // Writes the next speed (m/s, negative: stop within the step) of every running vehicle.
  virtual void decide(const DecideContext& context, std::span<double> next_speed_mps) const = 0;
};

// The driver of `kind`; a process-wide instance without state, so there is nothing to allocate or free.
const Driver& driver_for(DriverKind kind);

}  // namespace kernel
