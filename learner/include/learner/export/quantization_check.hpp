// The quantizer's acceptance check: whether an int16 network still decides as its float32 original, measured over
// the box every input can span — a policy's action (the Beta mean) over kernel/observation_features.hpp's feature
// box, with the quantizer's guaranteed bound; an interpolator's outputs (normalised driving points in [-1, 1]) over
// its input box, as a fraction of their range. `imin export --quantize int16` refuses a network whose error is
// above --max-action-error.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/export/quantizer.hpp"
#include "learner/streams.hpp"
#include "nn/model_file.hpp"

namespace learner {

// Points of the box every policy feature can span: interval 0.1-1 s, speeds and limits 0-30 m/s, distances
// 0-1000 m, flags 0-1; its two extreme corners first, then `count` uniform points of the stream
// `stream` (streams::kFeatureBoxPoints, or kFeatureBoxCalibration for the quantizer), as rows of
// kernel::kFeatureCount.
std::vector<float> feature_box_points(std::size_t count, std::uint64_t stream = streams::kFeatureBoxPoints);

// Inputs an interpolator can see (learner/data/interpolation_set.hpp), one column each, `inputs` rows: anchors
// anywhere in [-1, 1], the time since the first sighting in [0, 1] (100 s) and, with the gap as an input, a gap
// at least that long; `count` points of `stream` (streams::kInterpolatorBoxPoints, or kInterpolatorBoxCalibration).
Eigen::MatrixXd interpolator_box_points(std::uint32_t inputs, std::size_t count,
                                        std::uint64_t stream = streams::kInterpolatorBoxPoints);

// The points quantize() takes the box of `mlp`'s inputs and its formats from: the feature box for a policy (11
// inputs), the interpolator box for an interpolator's shape, else `count` uniform points of [-1, 1] per input; as
// rows, from the calibration streams (the check's points are others of the same boxes).
std::vector<float> input_box_points(const nn::MlpF32& mlp, std::size_t count = 2000);

// quantize() over input_box_points(mlp) with `calibration` rows, a policy (11 inputs, 2 outputs) with its Beta head.
kernel::Expected<QuantizedMlp> quantize_over_its_box(const nn::MlpF32& mlp, const std::vector<float>& calibration = {});

// What the check measured; `policy` and `interpolator` say which parts apply (a network of another shape is
// neither and passes unchecked).
struct QuantizationCheck {
  std::size_t points = 0;
  bool policy = false;
  QuantizationReport report;  // policy: the quantizer's report over the feature box
  bool interpolator = false;
  double worst_output_error = 0.0;  // interpolator: of the [-1, 1] range
  double mean_output_error = 0.0;
};

// Measures `fixed` (the int16 form of `original`, as a model file's network, `quantized` its layers) over 2,000
// points of the box of its kind.
QuantizationCheck check_quantization(const nn::Model& original, const nn::Model& fixed, const QuantizedMlp& quantized);

// Accepts the check when its worst error is at most `max_error`, else refuses with one line naming `model_path`,
// the error, the limit and what to do.
kernel::Expected<void> accept_quantization(const QuantizationCheck& check, double max_error,
                                           const std::string& model_path);

}  // namespace learner
