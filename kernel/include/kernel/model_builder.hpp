// build_model: compiles a ScenarioSpec (from a CityFlow config or a built-in generator) and the run's options into
// an immutable Model. This is the build phase: it may allocate, and it computes every size stepping needs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/driver_kind.hpp"
#include "kernel/expected.hpp"
#include "kernel/model.hpp"
#include "kernel/spec/scenario_spec.hpp"

namespace kernel {

// Where cameras sit: none, a zone 30-75 m before every stop line, a point at given distances on every lane, or
// every dense point kept with a probability.
struct CameraOptions {
  enum class Kind : std::uint8_t { none, signals, points, rate } kind = Kind::none;
  std::vector<double> points_m;   // points: distances from the lane start, metres
  double keep_probability = 0.0;  // rate: in (0, 1]
};

// Parses a camera preset: `none`, `signals`, `points:A,B,...` (metres) or `rate:p`; the error says what was expected.
Expected<CameraOptions> parse_camera_options(const std::string& text);

// The run's choices that are not part of the scenario files.
struct ModelOptions {
  std::int64_t duration_ms = 300'000;
  DriverKind driver = DriverKind::cityflow;
  CityflowVersion cityflow_version = CityflowVersion::current;  // CityFlow's rules to follow (see driver_kind.hpp)
  DynamicsMode dynamics = DynamicsMode::ideal;
  std::uint32_t substeps = 0;         // 0: 1 for ideal dynamics (exact), 10 per second for lagged
  std::optional<std::uint64_t> seed;  // overrides the scenario's seed
  CameraOptions cameras;
  bool use_signal_plan = true;            // drive signals by the scenario's signal plan when it has one
  bool policy_stop_lines = false;         // the policy driver keeps to stop lines as the other drivers do (model.hpp)
  bool cityflow_cap = false;              // every driver's speed capped by the cityflow driver's (model.hpp)
  bool policy_teacher_forced = false;     // the cityflow driver's speed executed, the policy's recorded (model.hpp)
  double krauss_sigma = 0.5;              // Krauss driver imperfection
  double idm_spread = 0.0;                // relative standard deviation of each vehicle's IDM a, b, T, v0
  double idm_accel_noise_mps2 = 0.0;      // white noise on IDM accelerations
  std::uint32_t max_vehicles = 1u << 22;  // refuse scenarios that would create more vehicles than this
  // Replay driver only: the recorded next speed of spawn ordinal i at its j-th running step is
  // replay_speeds[replay_first[i] + j]; replay_first has one entry per spawn plus a final sentinel.
  std::vector<std::uint32_t> replay_first;
  std::vector<double> replay_speeds;
};

// Compiles `scenario` with `options`; refuses (naming the file and field) negative lengths and speeds, lane paths
// that dead-end, and more vehicles than the network or `max_vehicles` can hold.
Expected<Model> build_model(const spec::ScenarioSpec& scenario, const ModelOptions& options);

}  // namespace kernel
