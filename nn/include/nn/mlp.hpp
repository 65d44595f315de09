// Multilayer perceptrons over caller-owned memory: a list of dense layers (weights row-major [outputs][inputs],
// one bias per output, an activation), evaluated in float32 or in int16 fixed point for a batch of input rows.
// Nothing here allocates; the caller provides the scratch the *_scratch_* functions ask for.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nn/activation.hpp"

namespace nn {

// A float32 dense layer: y = activation(W x + b).
struct DenseF32 {
  std::uint32_t inputs = 0;
  std::uint32_t outputs = 0;
  const float* weights = nullptr;  // outputs x inputs, row-major
  const float* bias = nullptr;     // outputs
  Activation activation = Activation::identity;
};

// A float32 network: layers[k].inputs == layers[k - 1].outputs.
struct MlpF32 {
  const DenseF32* layers = nullptr;
  std::uint32_t layer_count = 0;
};

// A fixed-point dense layer. Inputs and outputs are Q3.12 int16; weights are int16 with `weight_frac_bits`
// fractional bits; biases are int32 in the accumulator's format (12 + weight_frac_bits fractional bits). The
// int32 accumulator is rounded to Q3.12 by adding 2^(weight_frac_bits - 1) and shifting right arithmetically
// (round half up), then saturated to int16, then the activation is applied.
struct DenseQ16 {
  std::uint32_t inputs = 0;
  std::uint32_t outputs = 0;
  const std::int16_t* weights = nullptr;  // outputs x inputs, row-major
  const std::int32_t* bias = nullptr;     // outputs
  std::uint8_t weight_frac_bits = 0;      // 0 .. 15
  Activation activation = Activation::identity;
};

// A fixed-point network.
struct MlpQ16 {
  const DenseQ16* layers = nullptr;
  std::uint32_t layer_count = 0;
};

// Elements of scratch forward() needs for `batch` rows: two buffers of the widest hidden layer.
std::size_t scratch_elements(const MlpF32& mlp, std::uint32_t batch);
std::size_t scratch_elements(const MlpQ16& mlp, std::uint32_t batch);

// Bytes of scratch forward() needs for `batch` rows.
inline std::size_t scratch_bytes(const MlpF32& mlp, std::uint32_t batch) {
  return scratch_elements(mlp, batch) * sizeof(float);
}
inline std::size_t scratch_bytes(const MlpQ16& mlp, std::uint32_t batch) {
  return scratch_elements(mlp, batch) * sizeof(std::int16_t);
}

// Evaluates `mlp` on `batch` input rows (input: batch x inputs of layer 0), writing batch x outputs of the last
// layer to `output`; `scratch` holds scratch_elements(mlp, batch) elements.
void forward(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch);
void forward(const MlpQ16& mlp, const std::int16_t* input, std::uint32_t batch, std::int16_t* output,
             std::int16_t* scratch);

// The largest |accumulator| a fixed-point layer can reach over all int16 inputs: |bias| + sum |w| * 32768 plus
// the rounding term; forward() is free of int32 overflow when this is below 2^31 for every output (the quantizer
// and the model reader check it).
std::int64_t worst_case_accumulator(const DenseQ16& layer);

}  // namespace nn
