// The SIMD float32 forward pass, written once over a GCC vector type F of W floats and compiled once per
// instruction set (forward_sse2.cpp, forward_avx2.cpp, forward_avx512.cpp). Every output is computed with the
// reference kernel's operations in its order: the bias, then + w[i] * x[i] for i = 0, 1, ... (a rounded multiply,
// then a rounded add: the tree builds with -ffp-contract=off), then the activation of activation.cpp (tanh through
// tanh_lanes.hpp, the reference's own code). So every path agrees with forward_reference bit for bit
// (tests/nn/mlp_test.cpp checks every path on every instruction set this machine has).
//
// Two layouts:
//  - samples in lanes: W rows at a time; activations are stored feature-major (feature f of the block's sample j
//    at [f * W + j]) in scratch; 8 outputs are accumulated at once in registers, each weight broadcast to all
//    lanes. Rows past the batch's end are zeros and are not written back.
//  - outputs in lanes: one row at a time, W outputs at once from the layer's weights_by_input (inputs x outputs),
//    for rows that do not fill a block; outputs past the last multiple of W go through the scalar loop.
// Internal to nn/src, in an anonymous namespace: each instruction set's translation unit has its own copy.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nn/mlp.hpp"
#include "tanh_lanes.hpp"

namespace nn {
namespace {

template <class F>
inline F load_lanes(const float* p) {
  F v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

template <class F>
inline void store_lanes(float* p, F v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// The activation of one vector of pre-activations; sigmoid and softplus go lane by lane through activate().
template <class F, std::uint32_t W>
inline F activate_lanes(Activation kind, F z) {
  switch (kind) {
    case Activation::identity: return z;
    case Activation::relu: return z > 0.0f ? z : F{};  // as the reference: x > 0 ? x : 0 (NaN gives 0)
    case Activation::tanh: return tanh_lanes(z);
    case Activation::sigmoid:
    case Activation::softplus: break;
  }
  for (std::uint32_t j = 0; j < W; ++j) z[j] = activate(kind, z[j]);
  return z;
}

// M outputs o0 .. o0 + M - 1 of `layer` for one block of W samples (in: inputs x W, out: outputs x W).
template <class F, std::uint32_t W, std::uint32_t M>
inline void output_group(const DenseF32& layer, std::uint32_t o0, const float* in, float* out) {
  F acc[M];
  const float* w[M];
  for (std::uint32_t m = 0; m < M; ++m) {
    acc[m] = splat<F>(layer.bias[o0 + m]);
    w[m] = layer.weights + static_cast<std::size_t>(o0 + m) * layer.inputs;
  }
  for (std::uint32_t i = 0; i < layer.inputs; ++i) {
    const F x = load_lanes<F>(in + static_cast<std::size_t>(i) * W);
    for (std::uint32_t m = 0; m < M; ++m) acc[m] = acc[m] + splat<F>(w[m][i]) * x;
  }
  for (std::uint32_t m = 0; m < M; ++m) {
    store_lanes(out + static_cast<std::size_t>(o0 + m) * W, activate_lanes<F, W>(layer.activation, acc[m]));
  }
}

// One layer for one block of W samples.
template <class F, std::uint32_t W>
inline void layer_block(const DenseF32& layer, const float* in, float* out) {
  std::uint32_t o = 0;
  for (; o + 8 <= layer.outputs; o += 8) output_group<F, W, 8>(layer, o, in, out);
  if (o + 4 <= layer.outputs) {
    output_group<F, W, 4>(layer, o, in, out);
    o += 4;
  }
  if (o + 2 <= layer.outputs) {
    output_group<F, W, 2>(layer, o, in, out);
    o += 2;
  }
  if (o < layer.outputs) output_group<F, W, 1>(layer, o, in, out);
}

// Rows r0 .. r0 + rows - 1 (rows <= W) with samples in lanes; scratch holds 2 x widest x W floats.
template <class F, std::uint32_t W>
void sample_block(const MlpF32& mlp, std::uint32_t widest, const float* input, std::uint32_t r0, std::uint32_t rows,
                  float* output, float* scratch) {
  float* in = scratch;
  float* out = scratch + static_cast<std::size_t>(widest) * W;
  const std::uint32_t n_in = mlp.layers[0].inputs;
  for (std::uint32_t i = 0; i < n_in; ++i) {
    for (std::uint32_t j = 0; j < W; ++j) {
      in[static_cast<std::size_t>(i) * W + j] = j < rows ? input[static_cast<std::size_t>(r0 + j) * n_in + i] : 0.0f;
    }
  }
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    layer_block<F, W>(mlp.layers[k], in, out);
    float* t = in;
    in = out;
    out = t;
  }
  const std::uint32_t n_out = mlp.layers[mlp.layer_count - 1].outputs;
  for (std::uint32_t j = 0; j < rows; ++j) {
    for (std::uint32_t o = 0; o < n_out; ++o) {
      output[static_cast<std::size_t>(r0 + j) * n_out + o] = in[static_cast<std::size_t>(o) * W + j];
    }
  }
}

// One row of `layer` with outputs in lanes (x: inputs, y: outputs); needs layer.weights_by_input.
template <class F, std::uint32_t W>
inline void row_layer(const DenseF32& layer, const float* x, float* y) {
  std::uint32_t o = 0;
  for (; o + W <= layer.outputs; o += W) {
    F acc = load_lanes<F>(layer.bias + o);
    const float* w = layer.weights_by_input + o;
    for (std::uint32_t i = 0; i < layer.inputs; ++i) {
      acc = acc + load_lanes<F>(w + static_cast<std::size_t>(i) * layer.outputs) * splat<F>(x[i]);
    }
    store_lanes(y + o, activate_lanes<F, W>(layer.activation, acc));
  }
  for (; o < layer.outputs; ++o) {
    const float* w = layer.weights + static_cast<std::size_t>(o) * layer.inputs;
    float sum = layer.bias[o];
    for (std::uint32_t i = 0; i < layer.inputs; ++i) sum += w[i] * x[i];
    y[o] = activate(layer.activation, sum);
  }
}

// One row with outputs in lanes; scratch holds 2 x widest floats.
template <class F, std::uint32_t W>
void one_row(const MlpF32& mlp, std::uint32_t widest, const float* x, float* y, float* scratch) {
  const float* in = x;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    float* out = k + 1 == mlp.layer_count ? y : scratch + (k % 2) * widest;
    row_layer<F, W>(mlp.layers[k], in, out);
    in = out;
  }
}

// The forward pass of `batch` rows: blocks of W samples, and the last batch % W rows one by one when every layer
// has weights_by_input and there are few of them (a block costs about as much as W / 4 single rows).
template <class F, std::uint32_t W>
void forward_lanes(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch) {
  std::uint32_t widest = 0;
  bool by_input = true;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    if (mlp.layers[k].inputs > widest) widest = mlp.layers[k].inputs;
    if (mlp.layers[k].outputs > widest) widest = mlp.layers[k].outputs;
    by_input = by_input && mlp.layers[k].weights_by_input != nullptr;
  }
  std::uint32_t r = 0;
  for (; r + W <= batch; r += W) sample_block<F, W>(mlp, widest, input, r, W, output, scratch);
  const std::uint32_t left = batch - r;
  if (left == 0) return;
  if (by_input && left * 4 <= W) {
    const std::uint32_t n_in = mlp.layers[0].inputs;
    const std::uint32_t n_out = mlp.layers[mlp.layer_count - 1].outputs;
    for (; r < batch; ++r) {
      one_row<F, W>(mlp, widest, input + static_cast<std::size_t>(r) * n_in, output + static_cast<std::size_t>(r) * n_out,
                    scratch);
    }
  } else {
    sample_block<F, W>(mlp, widest, input, r, left, output, scratch);
  }
}

}  // namespace
}  // namespace nn
