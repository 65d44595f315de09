#include "learner/nets/float_mlp.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/observation_features.hpp"
#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"

namespace learner {

FloatMlp initial_mlp(const std::vector<std::uint32_t>& widths, nn::Activation hidden, std::uint64_t seed,
                     std::uint64_t stream) {
  FloatMlp net;
  kernel::random::RandomStream random(seed, stream);
  const std::size_t layers = widths.size() - 1;
  net.weights.resize(layers);
  net.biases.resize(layers);
  for (std::size_t k = 0; k < layers; ++k) {
    const double sd = 1.0 / std::sqrt(static_cast<double>(widths[k]));
    net.weights[k].resize(static_cast<std::size_t>(widths[k]) * widths[k + 1]);
    for (float& w : net.weights[k]) w = static_cast<float>(sd * kernel::random::standard_normal(random));
    net.biases[k].assign(widths[k + 1], 0.0f);
  }
  for (std::size_t k = 0; k < layers; ++k) {
    net.layers.push_back({widths[k], widths[k + 1], net.weights[k].data(), net.biases[k].data(),
                          k + 1 == layers ? nn::Activation::identity : hidden});
  }
  return net;
}

FloatMlp top_speed_mlp() {
  FloatMlp mlp = initial_mlp({kernel::kFeatureCount, 2}, nn::Activation::tanh, 0, 0);
  for (std::vector<float>& w : mlp.weights) std::fill(w.begin(), w.end(), 0.0f);
  mlp.biases.back() = {1000.0f, -1000.0f};
  return mlp;
}

nn::Model float_model(const FloatMlp& mlp, float output_scale) {
  nn::Model model;
  model.format = nn::NumberFormat::float32;
  model.output_scale = output_scale;
  model.layer_count = static_cast<std::uint32_t>(mlp.layers.size());
  for (std::size_t k = 0; k < mlp.layers.size() && k < nn::kMaxLayers; ++k) model.f32[k] = mlp.layers[k];
  return model;
}

}  // namespace learner
