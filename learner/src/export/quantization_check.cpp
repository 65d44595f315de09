#include "learner/export/quantization_check.hpp"

#include <cstdio>

#include "kernel/observation_features.hpp"
#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/data/interpolation_set.hpp"
#include "learner/data/interpolator_pretraining.hpp"
#include "learner/streams.hpp"

namespace learner {
namespace {

constexpr std::size_t kPoints = 2000;

bool is_interpolator_shape(std::uint32_t inputs, std::uint32_t outputs) {
  return (inputs == static_cast<std::uint32_t>(interpolator_input_size(false)) ||
          inputs == static_cast<std::uint32_t>(interpolator_input_size(true))) &&
         outputs == static_cast<std::uint32_t>(kDrivingPointSize);
}

}  // namespace

std::vector<float> feature_box_points(std::size_t count, std::uint64_t stream) {
  constexpr int n = kernel::kFeatureCount;
  const float lo[n] = {0.1f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const float hi[n] = {1.0f, 1.5f, 1, 1.5f, 1, 1, 1, 1, 1, 1.5f, 1};
  std::vector<float> rows(lo, lo + n);
  rows.insert(rows.end(), hi, hi + n);
  kernel::random::RandomStream random(streams::kExportSeed, stream);
  for (std::size_t r = 0; r < count; ++r) {
    for (int i = 0; i < n; ++i) {
      rows.push_back(lo[i] + static_cast<float>(kernel::random::uniform01(random)) * (hi[i] - lo[i]));
    }
  }
  return rows;
}

Eigen::MatrixXd interpolator_box_points(std::uint32_t inputs, std::size_t count, std::uint64_t stream) {
  constexpr int k = kDrivingPointSize;
  Eigen::MatrixXd x(inputs, static_cast<Eigen::Index>(count));
  kernel::random::RandomStream random(streams::kExportSeed, stream);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (int i = 0; i < 2 * k; ++i) x(i, c) = -1.0 + 2.0 * kernel::random::uniform01(random);
    x(2 * k, c) = kernel::random::uniform01(random);
    if (inputs > 2 * k + 1) x(2 * k + 1, c) = x(2 * k, c) + (1.0 - x(2 * k, c)) * kernel::random::uniform01(random);
  }
  return x;
}

std::vector<float> input_box_points(const nn::MlpF32& mlp, std::size_t count) {
  const std::uint32_t inputs = mlp.layers[0].inputs;
  const std::uint32_t outputs = mlp.layers[mlp.layer_count - 1].outputs;
  if (inputs == static_cast<std::uint32_t>(kernel::kFeatureCount)) {
    return feature_box_points(count, streams::kFeatureBoxCalibration);
  }
  std::vector<float> rows;
  if (is_interpolator_shape(inputs, outputs)) {
    const Eigen::MatrixXd x = interpolator_box_points(inputs, count, streams::kInterpolatorBoxCalibration);
    rows.assign(x.data(), x.data() + x.size());  // column-major: one column per point is one row per point
    return rows;
  }
  kernel::random::RandomStream random(streams::kExportSeed, streams::kOtherBoxCalibration);
  for (std::size_t k = 0; k < count * inputs; ++k) {
    rows.push_back(static_cast<float>(-1.0 + 2.0 * kernel::random::uniform01(random)));
  }
  return rows;
}

kernel::Expected<QuantizedMlp> quantize_over_its_box(const nn::MlpF32& mlp, const std::vector<float>& calibration) {
  const bool policy = mlp.layers[0].inputs == static_cast<std::uint32_t>(kernel::kFeatureCount) &&
                      mlp.layers[mlp.layer_count - 1].outputs == 2;
  return quantize(mlp, input_box_points(mlp), calibration, policy);
}

QuantizationCheck check_quantization(const nn::Model& original, const nn::Model& fixed, const QuantizedMlp& quantized) {
  QuantizationCheck check;
  const nn::MlpF32 mlp = original.mlp_f32();
  const std::uint32_t inputs = mlp.layers[0].inputs;
  const std::uint32_t outputs = mlp.layers[original.layer_count - 1].outputs;
  // A policy: its action over the feature box, with the guaranteed bound.
  if (inputs == static_cast<std::uint32_t>(kernel::kFeatureCount)) {
    check.policy = true;
    check.points = kPoints + 2;
    check.report = report_quantization(mlp, quantized, feature_box_points(kPoints));
  }
  // An interpolator: its outputs are normalised driving points in [-1, 1]; the error is a fraction of that range.
  if (is_interpolator_shape(inputs, outputs)) {
    check.interpolator = true;
    check.points = kPoints;
    const Eigen::MatrixXd x = interpolator_box_points(inputs, kPoints);
    const Eigen::MatrixXd error = (run_interpolator(fixed, x) - run_interpolator(original, x)).cwiseAbs() / 2.0;
    check.worst_output_error = error.maxCoeff();
    check.mean_output_error = error.mean();
  }
  return check;
}

kernel::Expected<void> accept_quantization(const QuantizationCheck& check, double max_error,
                                           const std::string& model_path) {
  char why[400];
  if (check.policy && !(check.report.worst_action_error <= max_error)) {
    std::snprintf(why, sizeof why,
                  "%s: --quantize int16: the int16 action differs from the float32 action by up to %.3f (of 1) "
                  "on the feature box, above --max-action-error %g; the output layer's pre-activations are bounded by "
                  "%.2f there (its format Q%d.%d); keep float32 (--quantize none) or raise --max-action-error",
                  model_path.c_str(), check.report.worst_action_error, max_error,
                  check.report.layers.back().pre_activation_bound, 15 - check.report.layers.back().output_frac_bits,
                  check.report.layers.back().output_frac_bits);
    return kernel::Error{why};
  }
  if (check.interpolator && !(check.worst_output_error <= max_error)) {
    std::snprintf(why, sizeof why,
                  "%s: --quantize int16: the int16 interpolator's outputs differ from float32 by up to %.3f of their "
                  "range, above --max-action-error %g; keep float32 (--quantize none) or raise --max-action-error",
                  model_path.c_str(), check.worst_output_error, max_error);
    return kernel::Error{why};
  }
  return {};
}

}  // namespace learner
