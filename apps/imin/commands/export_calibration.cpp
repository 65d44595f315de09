#include "commands/export_calibration.hpp"

#include "formats/run_spec.hpp"
#include "kernel/simulator.hpp"
#include "learner/data/feature_rows.hpp"
#include "learner/data/interpolation_set.hpp"
#include "learner/data/interpolator_pretraining.hpp"

namespace imin_app {
namespace {

constexpr int kEvery = 5;
constexpr double kSpeedScaleMps = 20.0;

kernel::Expected<void> record(const RunSpec& spec, std::vector<float>& rows) {
  kernel::Expected<PreparedRun> prepared = prepare_run(spec);
  if (!prepared.ok()) return prepared.error();
  const kernel::Model& model = prepared.value().model;
  kernel::Simulator simulator(model);
  if (spec.driver == "policy") {
    kernel::Expected<void> set = simulator.set_policy(prepared.value().policy);
    if (!set.ok()) return set.error();
  }
  kernel::State state(model);
  learner::FeatureRows sink(model, kEvery, static_cast<std::size_t>(-1));
  const std::int64_t steps = model.duration_ms / model.interval_ms;
  for (std::int64_t k = 0; k < steps; ++k) simulator.step(state, &sink);
  rows.insert(rows.end(), sink.features.begin(), sink.features.end());
  return {};
}

}  // namespace

kernel::Expected<std::vector<float>> calibration_rows(const std::string& scenario, const std::string& model_path,
                                                      const nn::Model& model) {
  const std::uint32_t inputs = model.f32[0].inputs;
  const std::uint32_t outputs = model.f32[model.layer_count - 1].outputs;
  RunSpec spec;
  spec.scenario = scenario;
  spec.duration_s = 300.0;
  std::vector<float> rows;
  if (inputs == static_cast<std::uint32_t>(kernel::kFeatureCount) && outputs == 2) {
    kernel::Expected<void> expert = record(spec, rows);
    if (!expert.ok()) return kernel::Error{"--calibrate-on " + scenario + ": " + expert.error().message};
    spec.driver = "policy";
    spec.model = model_path;
    kernel::Expected<void> rollout = record(spec, rows);
    if (!rollout.ok()) return kernel::Error{"--calibrate-on " + scenario + ": " + rollout.error().message};
    return rows;
  }
  if (inputs == static_cast<std::uint32_t>(learner::interpolator_input_size(false)) ||
      inputs == static_cast<std::uint32_t>(learner::interpolator_input_size(true))) {
    kernel::Expected<PreparedRun> prepared = prepare_run(spec);
    if (!prepared.ok()) return kernel::Error{"--calibrate-on " + scenario + ": " + prepared.error().message};
    const learner::RolloutBatch batch = learner::simulated_batch(prepared.value().model, kSpeedScaleMps);
    const bool gap_input = inputs == static_cast<std::uint32_t>(learner::interpolator_input_size(true));
    const learner::InterpolationSet set =
        learner::downsample(batch, learner::generated_driving_points(batch), gap_input);
    rows.assign(set.inputs.data(), set.inputs.data() + set.inputs.size());  // one column per example: one row each
    return rows;
  }
  return kernel::Error{"--calibrate-on: the model is neither a policy (11 inputs, 2 outputs) nor an interpolator"};
}

}  // namespace imin_app
