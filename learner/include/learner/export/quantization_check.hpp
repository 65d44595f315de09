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
#include "nn/model_file.hpp"

namespace learner {

// Points of the box every policy feature can span: interval 0.1-1 s, speeds and limits 0-30 m/s, distances
// 0-1000 m, flags 0-1; its two extreme corners first, then `count` uniform points of the stream
// streams::kFeatureBoxPoints, as rows of kernel::kFeatureCount.
std::vector<float> feature_box_points(std::size_t count);

// Inputs an interpolator can see (learner/data/interpolation_set.hpp), one column each, `inputs` rows: anchors
// anywhere in [-1, 1], the time since the first sighting in [0, 1] (100 s) and, with the gap as an input, a gap
// at least that long; `count` points of the stream streams::kInterpolatorBoxPoints.
Eigen::MatrixXd interpolator_box_points(std::uint32_t inputs, std::size_t count);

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
