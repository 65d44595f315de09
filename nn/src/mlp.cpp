#include "nn/mlp.hpp"

#include "forward_levels.hpp"

namespace nn {
namespace {

// The widest layer of `mlp`, inputs and outputs both.
std::size_t widest_layer(const MlpF32& mlp) {
  std::size_t widest = 0;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    if (mlp.layers[k].inputs > widest) widest = mlp.layers[k].inputs;
    if (mlp.layers[k].outputs > widest) widest = mlp.layers[k].outputs;
  }
  return widest;
}

template <class Mlp>
std::size_t widest_hidden(const Mlp& mlp) {
  std::size_t widest = 0;
  for (std::uint32_t k = 0; k + 1 < mlp.layer_count; ++k) {
    if (mlp.layers[k].outputs > widest) widest = mlp.layers[k].outputs;
  }
  return widest;
}

void dense(const DenseF32& layer, const float* in, std::uint32_t batch, float* out) {
  for (std::uint32_t r = 0; r < batch; ++r) {
    const float* x = in + static_cast<std::size_t>(r) * layer.inputs;
    float* y = out + static_cast<std::size_t>(r) * layer.outputs;
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      const float* w = layer.weights + static_cast<std::size_t>(o) * layer.inputs;
      float sum = layer.bias[o];
      for (std::uint32_t i = 0; i < layer.inputs; ++i) sum += w[i] * x[i];
      y[o] = activate(layer.activation, sum);
    }
  }
}

void dense(const DenseQ16& layer, const std::int16_t* in, std::uint32_t batch, std::int16_t* out) {
  for (std::uint32_t r = 0; r < batch; ++r) {
    const std::int16_t* x = in + static_cast<std::size_t>(r) * layer.inputs;
    std::int16_t* y = out + static_cast<std::size_t>(r) * layer.outputs;
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      const std::int16_t* w = layer.weights + static_cast<std::size_t>(o) * layer.inputs;
      std::int32_t acc = layer.bias[o];
      for (std::uint32_t i = 0; i < layer.inputs; ++i) acc += static_cast<std::int32_t>(w[i]) * x[i];
      const std::int16_t pre = requantize(acc, layer.multiplier[o], layer.shift);
      y[o] = activate_fixed(layer.activation, pre, layer.output_frac_bits);
    }
  }
}

template <class Mlp, class T>
void run(const Mlp& mlp, const T* input, std::uint32_t batch, T* output, T* scratch) {
  const std::size_t half = widest_hidden(mlp) * batch;
  const T* in = input;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    T* out = k + 1 == mlp.layer_count ? output : scratch + (k % 2) * half;
    dense(mlp.layers[k], in, batch, out);
    in = out;
  }
}

}  // namespace

std::size_t scratch_elements(const MlpF32& mlp, std::uint32_t batch) {
  const std::size_t rows = 2 * widest_hidden(mlp) * batch;
  const std::size_t blocks = 2 * widest_layer(mlp) * detail::kWidestLanes;
  return rows > blocks ? rows : blocks;
}
std::size_t scratch_elements(const MlpQ16& mlp, std::uint32_t batch) { return 2 * widest_hidden(mlp) * batch; }

void forward_reference(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch) {
  run(mlp, input, batch, output, scratch);
}

bool simd_level_available(SimdLevel level) {
  switch (level) {
    case SimdLevel::scalar:
      return true;
    case SimdLevel::sse2:
      return detail::kHasX86Kernels;
    case SimdLevel::avx2:
      return detail::kHasX86Kernels && detail::processor_has_avx2();
    case SimdLevel::avx512:
      return detail::kHasX86Kernels && detail::processor_has_avx512f();
  }
  return false;
}

SimdLevel best_simd_level() {
  static const SimdLevel best = simd_level_available(SimdLevel::avx512) ? SimdLevel::avx512
                                : simd_level_available(SimdLevel::avx2) ? SimdLevel::avx2
                                : simd_level_available(SimdLevel::sse2) ? SimdLevel::sse2
                                                                        : SimdLevel::scalar;
  return best;
}

void forward_at(SimdLevel level, const MlpF32& mlp, const float* input, std::uint32_t batch, float* output,
                float* scratch) {
  if (batch == 0 || mlp.layer_count == 0) return;
  if (!simd_level_available(level)) level = SimdLevel::scalar;
  switch (level) {
    case SimdLevel::sse2:
      detail::forward_sse2(mlp, input, batch, output, scratch);
      return;
    case SimdLevel::avx2:
      detail::forward_avx2(mlp, input, batch, output, scratch);
      return;
    case SimdLevel::avx512:
      detail::forward_avx512(mlp, input, batch, output, scratch);
      return;
    case SimdLevel::scalar:
      break;
  }
  forward_reference(mlp, input, batch, output, scratch);
}

void forward(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch) {
  forward_at(best_simd_level(), mlp, input, batch, output, scratch);
}

std::size_t weights_by_input_elements(const MlpF32& mlp) {
  std::size_t n = 0;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    n += static_cast<std::size_t>(mlp.layers[k].inputs) * mlp.layers[k].outputs;
  }
  return n;
}

MlpF32 with_weights_by_input(const MlpF32& mlp, float* storage, DenseF32* layers) {
  float* next = storage;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const DenseF32& from = mlp.layers[k];
    for (std::uint32_t o = 0; o < from.outputs; ++o) {
      for (std::uint32_t i = 0; i < from.inputs; ++i) {
        next[static_cast<std::size_t>(i) * from.outputs + o] =
            from.weights[static_cast<std::size_t>(o) * from.inputs + i];
      }
    }
    layers[k] = from;
    layers[k].weights_by_input = next;
    next += static_cast<std::size_t>(from.inputs) * from.outputs;
  }
  return {layers, mlp.layer_count};
}

void forward(const MlpQ16& mlp, const std::int16_t* input, std::uint32_t batch, std::int16_t* output,
             std::int16_t* scratch) {
  run(mlp, input, batch, output, scratch);
}

std::int16_t requantize(std::int32_t acc, std::int32_t multiplier, int shift) {
  // The high word of the rounded 64-bit product (SMMULR), then a rounding shift; both shifts are floors (C++20).
  const auto t =
      static_cast<std::int32_t>((static_cast<std::int64_t>(acc) * multiplier + (std::int64_t{1} << 31)) >> 32);
  const std::int32_t scaled = (t + (std::int32_t{1} << (shift - 33))) >> (shift - 32);
  if (scaled > 32767) return 32767;
  if (scaled < -32768) return -32768;
  return static_cast<std::int16_t>(scaled);
}

std::int64_t worst_case_accumulator(const DenseQ16& layer, std::int32_t input_bound) {
  std::int64_t worst = 0;
  for (std::uint32_t o = 0; o < layer.outputs; ++o) {
    std::int64_t sum = layer.bias[o] < 0 ? -static_cast<std::int64_t>(layer.bias[o]) : layer.bias[o];
    for (std::uint32_t i = 0; i < layer.inputs; ++i) {
      const std::int64_t w = layer.weights[static_cast<std::size_t>(o) * layer.inputs + i];
      sum += (w < 0 ? -w : w) * input_bound;
    }
    if (sum > worst) worst = sum;
  }
  return worst;
}

}  // namespace nn
