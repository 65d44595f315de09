// The calibration rows of `imin export --quantize int16 --calibrate-on SCENARIO`: the points a model really sees,
// beside the box the quantizer always covers. A policy: the observation features of every 5th driving point of a
// run of the scenario with its default driver (the kind of driving an expert does) and of a run with the policy
// itself driving (its rollout). An interpolator: the inputs of the examples of the first run, downsampled at the
// scenario's cameras.
#pragma once

#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "nn/model_file.hpp"

namespace imin_app {

// The rows (the model's input width each) for `model` (float32, read from `model_path`) on the built-in scenario or
// scenario file `scenario`, 300 s each run; the error names the scenario or the model.
kernel::Expected<std::vector<float>> calibration_rows(const std::string& scenario, const std::string& model_path,
                                                      const nn::Model& model);

}  // namespace imin_app
