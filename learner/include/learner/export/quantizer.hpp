// The quantizer: a float32 MLP becomes the int16 fixed-point form of nn/ (nn/mlp.hpp's DenseQ16): an input format
// chosen from the box of the inputs, per layer an activation format chosen from the pre-activations' range over
// that box (interval bounds of the float network) and over calibration inputs (what it really sees), weights
// scaled per output row, int32 biases, and a requantising multiplier per row with one shift per layer (the
// TFLite Micro and CMSIS-NN int16 convention, with power-of-two activation formats). With it a report: each
// layer's formats, its accumulator bound (checked below 2^31 for every possible input), the measured error of the
// outputs and of the policy's action over a set of inputs, and a guaranteed bound of the action error over the
// whole input box those inputs span.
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
  std::vector<std::vector<std::int32_t>> multipliers;
  std::vector<nn::DenseQ16> layers;
  // The network (valid while this object lives and is not moved from).
  nn::MlpQ16 mlp() const { return {layers.data(), static_cast<std::uint32_t>(layers.size())}; }
};

// One layer's quantization.
struct LayerQuantization {
  int input_frac_bits = 12;
  int output_frac_bits = 12;  // the pre-activation's (and the output's) format, Q(15-p).p
  int shift = 0;              // the requantising shift
  double max_abs_weight = 0.0;
  double max_weight_rounding = 0.0;    // max |w - quantized w|
  std::int64_t worst_accumulator = 0;  // over every input the layer can get; below 2^31
  double pre_activation_bound = 0.0;   // max |pre-activation| over the input box (float network, interval bounds)
  double calibrated_range = 0.0;       // max |pre-activation| over the box points and calibration inputs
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

// The worst |activate_fixed(kind, x, frac_bits) - kind(x)| over every int16 input x, in real units, measured from
// nn/'s tables against double precision (0 for identity and relu); the bound below is built on these.
double activation_table_error(nn::Activation kind, int frac_bits = 12);

// Quantizes `mlp` for inputs in the box spanned by `box_points` (rows of mlp's input width). The input format is
// the finest that holds the box and the calibration rows. Each layer's format is the finest (at most 15 fractional
// bits; tanh and sigmoid Q3.12 in and Q1.14 out, their tables'; softplus at most 12) that holds its pre-activations:
// the interval bound over the box when that is within 1.25 times what the box points and `calibration` rows reach
// (or that reach, if larger), else 1.25 times their reach (the bound then counts the saturation the box could
// cause). Each output row's weight scale is the finest that holds its largest weight and keeps the worst-case
// accumulator below 2^31. Refuses, naming the layer, when a layer's range exceeds int16 or its requantisation has no
// shift in 33..62. A policy's outputs feed the Beta head's softplus, so with `beta_head` its last layer has at most
// 12 fractional bits.
kernel::Expected<QuantizedMlp> quantize(const nn::MlpF32& mlp, const std::vector<float>& box_points,
                                        const std::vector<float>& calibration = {}, bool beta_head = false);

// Per layer, the largest |pre-activation| of the float network over the rows of `points` (what they reach) and
// over the whole box they span (interval bounds: guaranteed, and looser with depth).
std::vector<double> pre_activation_reach(const nn::MlpF32& mlp, const std::vector<float>& points);
std::vector<double> pre_activation_bound(const nn::MlpF32& mlp, const std::vector<float>& points);

// Compares `fixed` with `mlp` on `inputs` (rows of mlp's input width) and bounds the action error (the Beta mean
// of the two outputs, nn/beta_head.hpp) over the box of those inputs by propagating every rounding, table,
// requantisation and saturation error through the layers; the bound includes the float network's own rounding.
QuantizationReport report_quantization(const nn::MlpF32& mlp, const QuantizedMlp& fixed,
                                       const std::vector<float>& inputs);

}  // namespace learner
