// FloatMlp: a float32 MLP that owns its weights (the learner's working form of a policy or discriminator), and
// its deterministic initialisation from the project RNG.
#pragma once

#include <cstdint>
#include <vector>

#include "nn/mlp.hpp"
#include "nn/model_file.hpp"

namespace learner {

// An MLP with its own storage.
struct FloatMlp {
  std::vector<std::vector<float>> weights;  // per layer, outputs x inputs
  std::vector<std::vector<float>> biases;
  std::vector<nn::DenseF32> layers;
  // The network (valid while this object lives and is not resized).
  nn::MlpF32 mlp() const { return {layers.data(), static_cast<std::uint32_t>(layers.size())}; }
};

// An MLP of the given widths (widths[0] inputs ... widths.back() outputs) with `hidden` activations on every layer
// but the last (identity), weights N(0, 1 / fan_in) and biases 0, drawn from RandomStream(seed, stream).
FloatMlp initial_mlp(const std::vector<std::uint32_t>& widths, nn::Activation hidden, std::uint64_t seed,
                     std::uint64_t stream);

// The sanity policy of the paper's protocol (issue 28): one layer of zero weights whose Beta head asks for nearly
// its whole output scale at every input (logits 1000 and -1000: alpha 1001, beta 1, mean 0.999, a draw below 0.83
// with probability 0.83^1001, about 1e-81), so that a policy driver capped by CityFlow's speed drives as CityFlow.
FloatMlp top_speed_mlp();

// The float32 nn::Model of `mlp` with `output_scale` (the policy's speed scale, m/s), as the kernel's policy
// driver takes it; its layers point into `mlp`, which must outlive it and stay unchanged in size.
nn::Model float_model(const FloatMlp& mlp, float output_scale);

}  // namespace learner
