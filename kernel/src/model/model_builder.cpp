// The model builder: a scenario and options to an immutable Model, concept by concept in a fixed order (the
// working state and the files of each concept: model/builder.hpp).
#include "kernel/model_builder.hpp"

#include <algorithm>
#include <cmath>

#include "model/builder.hpp"

namespace kernel::model_build {
namespace {

// Longest lagged-dynamics substep, in actuator lags, that RK4 steps stably with a margin (see build()).
constexpr double kStableLagMultiple = 2.5;

}  // namespace

std::string fmt(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string roadnet_name(const spec::ScenarioSpec& scenario) {
  return scenario.roadnet_path.empty() ? "scenario " + scenario.name : scenario.roadnet_path;
}

Expected<Model> Builder::build() {
  model_.interval_ms = scenario_.interval_ms;
  model_.duration_ms = options_.duration_ms;
  model_.seed = options_.seed.value_or(scenario_.seed);
  model_.driver = options_.driver;
  model_.cityflow_version = options_.cityflow_version;
  model_.rules = cityflow_rules(options_.cityflow_version);
  model_.dynamics = options_.dynamics;
  model_.external_signal_control = scenario_.external_signal_control;
  model_.policy_stop_lines = options_.policy_stop_lines;
  model_.cityflow_cap = options_.cityflow_cap;
  model_.policy_teacher_forced = options_.policy_teacher_forced;
  if (options_.substeps > 0) {
    model_.substeps = options_.substeps;
  } else {
    model_.substeps = options_.dynamics == DynamicsMode::ideal
                          ? 1u
                          : static_cast<std::uint32_t>(std::max<std::int64_t>(1, model_.interval_ms / 100));
  }
  if (model_.interval_ms <= 0 || options_.duration_ms < 0) {
    return Error{"scenario " + scenario_.name + ": interval " + std::to_string(model_.interval_ms) + " ms, duration " +
                 std::to_string(options_.duration_ms) +
                 " ms; expected a positive interval and a non-negative duration"};
  }
  // The lagged actuator a' = (u - a) / lag is stiff for long substeps: classic RK4 grows without bound past
  // h = 2.785 lag (where |R(-h / lag)| = 1), which SUNDIALS ends as "too much accuracy requested". Refused with a
  // margin (|R(-2.5)| = 0.65) rather than diverging.
  if (model_.dynamics == DynamicsMode::lagged) {
    const double substep_s = static_cast<double>(model_.interval_ms) / 1000.0 / model_.substeps;
    const double most_s = kStableLagMultiple * model_.lagged.actuator_lag_s;
    if (substep_s > most_s) {
      const auto fewest =
          static_cast<std::uint32_t>(std::ceil(static_cast<double>(model_.interval_ms) / 1000.0 / most_s));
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

}  // namespace kernel::model_build

namespace kernel {

Expected<Model> build_model(const spec::ScenarioSpec& scenario, const ModelOptions& options) {
  return model_build::Builder(scenario, options).build();
}

}  // namespace kernel
