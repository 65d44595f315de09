#include "learner/trainable_mlp.hpp"

#include <cmath>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"

namespace learner {
namespace {

double activate(nn::Activation kind, double x) {
  switch (kind) {
    case nn::Activation::identity: return x;
    case nn::Activation::relu: return x > 0.0 ? x : 0.0;
    case nn::Activation::tanh: return std::tanh(x);
    case nn::Activation::sigmoid: return x >= 0.0 ? 1.0 / (1.0 + std::exp(-x)) : std::exp(x) / (1.0 + std::exp(x));
    case nn::Activation::softplus: return std::log1p(std::exp(-std::fabs(x))) + (x > 0.0 ? x : 0.0);
  }
  return x;
}

// d activate / d x at pre-activation x (ReLU: 0 at x = 0, as the subgradient of choice).
double slope(nn::Activation kind, double x) {
  switch (kind) {
    case nn::Activation::identity: return 1.0;
    case nn::Activation::relu: return x > 0.0 ? 1.0 : 0.0;
    case nn::Activation::tanh: {
      const double t = std::tanh(x);
      return 1.0 - t * t;
    }
    case nn::Activation::sigmoid:
    case nn::Activation::softplus: {
      const double s = activate(nn::Activation::sigmoid, x);
      return kind == nn::Activation::sigmoid ? s * (1.0 - s) : s;
    }
  }
  return 1.0;
}

Eigen::MatrixXd apply(nn::Activation kind, const Eigen::MatrixXd& z) {
  Eigen::MatrixXd out(z.rows(), z.cols());
  for (Eigen::Index c = 0; c < z.cols(); ++c) {
    for (Eigen::Index r = 0; r < z.rows(); ++r) out(r, c) = activate(kind, z(r, c));
  }
  return out;
}

Eigen::MatrixXd slopes(nn::Activation kind, const Eigen::MatrixXd& z) {
  Eigen::MatrixXd out(z.rows(), z.cols());
  for (Eigen::Index c = 0; c < z.cols(); ++c) {
    for (Eigen::Index r = 0; r < z.rows(); ++r) out(r, c) = slope(kind, z(r, c));
  }
  return out;
}

}  // namespace

TrainableMlp::TrainableMlp(std::vector<LayerShape> layers) : layers_(std::move(layers)) {
  std::size_t total = 0;
  for (const LayerShape& l : layers_) {
    offsets_.push_back(total);
    total += static_cast<std::size_t>(l.outputs) * (l.inputs + 1u);
  }
  parameters_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(total));
}

Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> TrainableMlp::weights(std::size_t k) const {
  // Row-major outputs x inputs in the flat vector: a column-major matrix with outer stride 1 between rows is its
  // transpose, so view it as (inputs x outputs) column-major and let callers use .transpose().
  const LayerShape& l = layers_[k];
  return {parameters_.data() + offsets_[k], l.inputs, l.outputs, Eigen::OuterStride<>(l.inputs)};
}

Eigen::Map<const Eigen::VectorXd> TrainableMlp::biases(std::size_t k) const {
  const LayerShape& l = layers_[k];
  return {parameters_.data() + offsets_[k] + static_cast<std::size_t>(l.outputs) * l.inputs, l.outputs};
}

const Eigen::MatrixXd& TrainableMlp::forward(const Eigen::MatrixXd& input, MlpCache* cache) const {
  cache->inputs.resize(layers_.size());
  cache->pre_activations.resize(layers_.size());
  Eigen::MatrixXd h = input;
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    cache->inputs[k] = h;
    Eigen::MatrixXd z = weights(k).transpose() * h;
    z.colwise() += biases(k);
    h = apply(layers_[k].activation, z);
    cache->pre_activations[k] = std::move(z);
  }
  cache->output = std::move(h);
  return cache->output;
}

Eigen::MatrixXd TrainableMlp::backward(const MlpCache& cache, const Eigen::MatrixXd& d_output,
                                       Eigen::VectorXd* gradient) const {
  Eigen::MatrixXd d_h = d_output;
  for (std::size_t k = layers_.size(); k-- > 0;) {
    const LayerShape& l = layers_[k];
    const Eigen::MatrixXd d_z = d_h.cwiseProduct(slopes(l.activation, cache.pre_activations[k]));
    // dL/dW (outputs x inputs, row-major in the flat vector) = d_z * input^T; its transpose is column-major
    // (inputs x outputs), which is how the flat vector stores it.
    Eigen::Map<Eigen::MatrixXd> d_w(gradient->data() + offsets_[k], l.inputs, l.outputs);
    d_w.noalias() += cache.inputs[k] * d_z.transpose();
    Eigen::Map<Eigen::VectorXd> d_b(gradient->data() + offsets_[k] + static_cast<std::size_t>(l.outputs) * l.inputs,
                                    l.outputs);
    d_b += d_z.rowwise().sum();
    d_h = weights(k) * d_z;
  }
  return d_h;
}

Eigen::MatrixXd TrainableMlp::jvp(const MlpCache& cache, const Eigen::VectorXd& direction) const {
  Eigen::MatrixXd d_h = Eigen::MatrixXd::Zero(cache.inputs[0].rows(), cache.inputs[0].cols());
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const LayerShape& l = layers_[k];
    const Eigen::Map<const Eigen::MatrixXd> v_w(direction.data() + offsets_[k], l.inputs, l.outputs);
    const Eigen::Map<const Eigen::VectorXd> v_b(
        direction.data() + offsets_[k] + static_cast<std::size_t>(l.outputs) * l.inputs, l.outputs);
    Eigen::MatrixXd d_z = v_w.transpose() * cache.inputs[k];
    d_z.noalias() += weights(k).transpose() * d_h;
    d_z.colwise() += v_b;
    d_h = d_z.cwiseProduct(slopes(l.activation, cache.pre_activations[k]));
  }
  return d_h;
}

TrainableMlp initial_trainable_mlp(const std::vector<std::uint32_t>& widths, nn::Activation hidden,
                                   std::uint64_t seed, std::uint64_t stream) {
  std::vector<LayerShape> layers;
  for (std::size_t k = 0; k + 1 < widths.size(); ++k) {
    layers.push_back({widths[k], widths[k + 1], k + 2 == widths.size() ? nn::Activation::identity : hidden});
  }
  TrainableMlp mlp(layers);
  kernel::random::RandomStream random(seed, stream);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const double sd = 1.0 / std::sqrt(static_cast<double>(layers[k].inputs));
    // Row-major (output o, input i) is flat index offset + o * inputs + i.
    for (std::size_t j = 0; j < static_cast<std::size_t>(layers[k].outputs) * layers[k].inputs; ++j) {
      mlp.parameters()[static_cast<Eigen::Index>(mlp.weight_offset(k) + j)] = sd * kernel::random::standard_normal(random);
    }
  }
  return mlp;
}

FloatMlp to_float_mlp(const TrainableMlp& mlp) {
  FloatMlp out;
  const auto& layers = mlp.layers();
  out.weights.resize(layers.size());
  out.biases.resize(layers.size());
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const std::size_t n = static_cast<std::size_t>(layers[k].outputs) * layers[k].inputs;
    for (std::size_t j = 0; j < n; ++j) {
      out.weights[k].push_back(static_cast<float>(mlp.parameters()[static_cast<Eigen::Index>(mlp.weight_offset(k) + j)]));
    }
    for (std::uint32_t o = 0; o < layers[k].outputs; ++o) out.biases[k].push_back(static_cast<float>(mlp.biases(k)[o]));
  }
  for (std::size_t k = 0; k < layers.size(); ++k) {
    out.layers.push_back({layers[k].inputs, layers[k].outputs, out.weights[k].data(), out.biases[k].data(),
                          layers[k].activation});
  }
  return out;
}

TrainableMlp from_float_mlp(const nn::MlpF32& mlp) {
  std::vector<LayerShape> layers;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    layers.push_back({mlp.layers[k].inputs, mlp.layers[k].outputs, mlp.layers[k].activation});
  }
  TrainableMlp out(layers);
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const nn::DenseF32& l = mlp.layers[k];
    const std::size_t n = static_cast<std::size_t>(l.outputs) * l.inputs;
    for (std::size_t j = 0; j < n; ++j) out.parameters()[static_cast<Eigen::Index>(out.weight_offset(k) + j)] = l.weights[j];
    for (std::uint32_t o = 0; o < l.outputs; ++o) {
      out.parameters()[static_cast<Eigen::Index>(out.weight_offset(k) + n + o)] = l.bias[o];
    }
  }
  return out;
}

}  // namespace learner
