// The quantizer: a float32 MLP policy becomes the int16 fixed-point form of nn/ (Q3.12 activations, per-layer
// weight fractional bits, int32 biases), with a report of each layer's scale, its accumulator bound (checked
// below 2^31 for every possible input), the measured error of the outputs and of the policy's action over a set
// of inputs, and a guaranteed bound of the action error over the whole input box those inputs span.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/expected.hpp"
#include "nn/mlp.hpp"

namespace learner {

// A fixed-point network and the memory it points into.
struct QuantizedMlp {
  std::vector<std::vector<std::int16_t>> weights;
  std::vector<std::vector<std::int32_t>> biases;
  std::vector<nn::DenseQ16> layers;
  // The network (valid while this object lives and is not moved from).
  nn::MlpQ16 mlp() const { return {layers.data(), static_cast<std::uint32_t>(layers.size())}; }
};

// One layer's quantization.
struct LayerQuantization {
  int weight_frac_bits = 0;  // weights are integer x 2^-weight_frac_bits
  double max_abs_weight = 0.0;
  double max_weight_rounding = 0.0;    // max |w - quantized w|
  std::int64_t worst_accumulator = 0;  // over every int16 input; below 2^31
  double pre_activation_bound = 0.0;   // max |pre-activation| over the input box (float network)
};

// What the quantizer found.
struct QuantizationReport {
  std::vector<LayerQuantization> layers;
  double worst_output_error = 0.0;  // over the given inputs, max |fixed - float| of the network outputs
  double mean_output_error = 0.0;
  double worst_action_error = 0.0;  // of the Beta mean, over the given inputs
  double mean_action_error = 0.0;
  double action_error_bound = 0.0;  // guaranteed for every input in the box of the given inputs
};

// The worst |activate_q12(kind, x) - kind(x)| over every int16 input x, in real units, measured from nn/'s tables
// against double precision (0 for identity and relu); the bound below is built on these.
double activation_table_error(nn::Activation kind);

// Quantizes `mlp`: per layer, the most fractional bits (at most 15) that represent its largest weight and keep the
// worst-case accumulator below 2^31; refuses, naming the layer, when no number of bits does.
kernel::Expected<QuantizedMlp> quantize(const nn::MlpF32& mlp);

// Compares `fixed` with `mlp` on `inputs` (rows of mlp's input width) and bounds the action error (the Beta mean
// of the two outputs, nn/beta_head.hpp) over the box of those inputs by propagating every rounding, table and
// saturation error through the layers; the bound includes 1e-5 for the float network's own rounding.
QuantizationReport report_quantization(const nn::MlpF32& mlp, const QuantizedMlp& fixed,
                                       const std::vector<float>& inputs);

}  // namespace learner
