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
  // Optional: the same weights by input (inputs x outputs, W transposed), which lets forward() take single rows
  // with outputs in SIMD lanes; with_weights_by_input() makes them. The results are the same without it.
  const float* weights_by_input = nullptr;
};

// A float32 network: layers[k].inputs == layers[k - 1].outputs.
struct MlpF32 {
  const DenseF32* layers = nullptr;
  std::uint32_t layer_count = 0;
};

// A fixed-point dense layer, in the convention of TFLite Micro's and CMSIS-NN's int16 kernels: int16 inputs with
// `input_frac_bits` fractional bits (Q(15-f).f); int16 weights, each output row with its own real scale; int32
// biases in that row's accumulator scale (input scale x row scale); products summed in int32; the accumulator
// requantised to the layer's pre-activation format by one multiply and two rounding shifts, as CMSIS-NN and TFLite
// Micro do it: t = floor((acc x multiplier[o] + 2^31) / 2^32) (the high word of the rounded product, one SMMULR on a
// Cortex-M4), pre = saturate16(floor((t + 2^(shift - 33)) / 2^(shift - 32))) (round half up, twice); then the
// activation, to the layer's output format Q(15-p).p, p = `output_frac_bits`. The pre-activation has the outputs'
// format, except for tanh and sigmoid, whose tables take Q3.12 and give Q1.14 (p = 14); softplus has p <= 12.
struct DenseQ16 {
  std::uint32_t inputs = 0;
  std::uint32_t outputs = 0;
  const std::int16_t* weights = nullptr;     // outputs x inputs, row-major
  const std::int32_t* bias = nullptr;        // outputs
  const std::int32_t* multiplier = nullptr;  // outputs, each in [1, 2^31)
  std::uint8_t shift = 33;                   // kMinRequantShift .. kMaxRequantShift
  std::uint8_t input_frac_bits = 12;         // 0 .. 15
  std::uint8_t output_frac_bits = 12;        // 0 .. 15
  Activation activation = Activation::identity;
};

// The range of a requantising shift: at least 33, so that the second shift is at least 1; at most 62. A tanh or
// sigmoid layer's quantizer keeps it at most kMaxTableRequantShift, where the Cortex-M4 kernel fuses the table's
// offset into the rounding constant (the C header falls back to the plain path above it).
inline constexpr int kMinRequantShift = 33;
inline constexpr int kMaxRequantShift = 62;
inline constexpr int kMaxTableRequantShift = 46;

// The requantisation of an accumulator (DenseQ16): saturate16(floor((floor((acc x multiplier + 2^31) / 2^32) +
// 2^(shift - 33)) / 2^(shift - 32))).
std::int16_t requantize(std::int32_t acc, std::int32_t multiplier, int shift);

// A fixed-point network: layers[k].input_frac_bits == layers[k - 1].output_frac_bits.
struct MlpQ16 {
  const DenseQ16* layers = nullptr;
  std::uint32_t layer_count = 0;
  // Fractional bits of the inputs the network takes and of the outputs it gives.
  int input_frac_bits() const { return layers[0].input_frac_bits; }
  int output_frac_bits() const { return layers[layer_count - 1].output_frac_bits; }
};

// Elements of scratch forward() needs for `batch` rows: two buffers of the widest hidden layer per row, and at
// least two blocks of 16 rows of the widest layer (the SIMD kernels' feature-major blocks).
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
// layer to `output`; `scratch` holds scratch_elements(mlp, batch) elements. The float32 network runs on the best
// SIMD level of this processor (best_simd_level()) and gives forward_reference's bits on every level.
void forward(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch);
void forward(const MlpQ16& mlp, const std::int16_t* input, std::uint32_t batch, std::int16_t* output,
             std::int16_t* scratch);

// The float32 reference kernel: one row at a time, one output at a time, bias first and then + w[i] * x[i] in
// input order, then the activation (activate()). Every SIMD level reproduces it bit for bit.
void forward_reference(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch);

// The instruction sets the float32 forward pass has kernels for, from slowest to fastest. `scalar` is the
// reference; sse2 (4 samples per vector), avx2 (8) and avx512 (16) exist on x86-64 builds only.
enum class SimdLevel : std::uint8_t { scalar = 0, sse2 = 1, avx2 = 2, avx512 = 3 };

// Whether this build and processor can run `level` (the operating system's support for the registers included).
bool simd_level_available(SimdLevel level);

// The fastest level simd_level_available() allows; what forward() uses.
SimdLevel best_simd_level();

// forward() on a chosen level; a level that is not available runs the reference instead.
void forward_at(SimdLevel level, const MlpF32& mlp, const float* input, std::uint32_t batch, float* output,
                float* scratch);

// Floats with_weights_by_input() needs for `mlp`: the sum of every layer's inputs x outputs.
std::size_t weights_by_input_elements(const MlpF32& mlp);

// Writes every layer's weights by input into `storage` (weights_by_input_elements(mlp) floats) and returns `mlp`
// with those layers: copies of mlp's descriptors in `layers` (mlp.layer_count of them) pointing at `storage`.
// Both must outlive the returned network, and stay in step with mlp's weights (make it again after a change).
MlpF32 with_weights_by_input(const MlpF32& mlp, float* storage, DenseF32* layers);

// The largest |accumulator| a fixed-point layer can reach when every |input| is at most `input_bound` (32768, any
// int16, for a network's first layer; the previous activation's activation_output_bound() for the others):
// |bias| + sum |w| x input_bound. forward() is free of int32 overflow when this is below 2^31 for every output (the
// quantizer and the model reader check it).
std::int64_t worst_case_accumulator(const DenseQ16& layer, std::int32_t input_bound = 32768);

}  // namespace nn
