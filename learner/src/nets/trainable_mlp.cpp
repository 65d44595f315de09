#include "learner/nets/trainable_mlp.hpp"

#include "elementary/activations.hpp"
#include "learner/nets/dense_products.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"

namespace learner {
namespace {

// d activate / d x at pre-activation x (ReLU: 0 at x = 0, as the subgradient of choice).
double slope_at(nn::Activation kind, double x) {
  switch (kind) {
    case nn::Activation::identity:
      return 1.0;
    case nn::Activation::relu:
      return x > 0.0 ? 1.0 : 0.0;
    case nn::Activation::tanh: {
      const double t = elementary::tanh(x);
      return 1.0 - t * t;
    }
    case nn::Activation::sigmoid:
    case nn::Activation::softplus: {
      const double s = activate_double(nn::Activation::sigmoid, x);
      return kind == nn::Activation::sigmoid ? s * (1.0 - s) : s;
    }
  }
  return 1.0;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define IMIN_ELEMENTWISE __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define IMIN_ELEMENTWISE
#endif

// ReLU and its slope element by element (vectorised copies: the same operations, target_clones), as
// activate_double and slope_at compute them.
IMIN_ELEMENTWISE void relu_with_slope(const double* __restrict in, double* __restrict out, double* __restrict slope,
                                      std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = in[i] > 0.0 ? in[i] : 0.0;
    slope[i] = in[i] > 0.0 ? 1.0 : 0.0;
  }
}

// Writes activate(z) to `out` and its slope to `slope` (from the activation's value where that is cheaper).
void activate_with_slope(nn::Activation kind, const Eigen::MatrixXd& z, Eigen::MatrixXd& out, Eigen::MatrixXd& slope) {
  out.resize(z.rows(), z.cols());
  slope.resize(z.rows(), z.cols());
  const Eigen::Index n = z.size();
  const double* in = z.data();
  double* y = out.data();
  double* d = slope.data();
  switch (kind) {
    case nn::Activation::tanh:
      elementary::tanh_with_slope(in, y, d, static_cast<std::size_t>(n));
      return;
    case nn::Activation::relu:
      relu_with_slope(in, y, d, static_cast<std::size_t>(n));
      return;
    case nn::Activation::sigmoid:
      for (Eigen::Index i = 0; i < n; ++i) {
        y[i] = elementary::sigmoid_core(in[i]);
        d[i] = y[i] * (1.0 - y[i]);
      }
      return;
    default:
      for (Eigen::Index i = 0; i < n; ++i) {
        y[i] = activate_double(kind, in[i]);
        d[i] = slope_at(kind, in[i]);
      }
      return;
  }
}

// `w` (row-major outputs x inputs) transposed into `out` (inputs x outputs), so that consecutive outputs of one input
// are contiguous for the SIMD products.
const double* transposed(const double* w, std::uint32_t outputs, std::uint32_t inputs, std::vector<double>& out) {
  out.resize(static_cast<std::size_t>(inputs) * outputs);
  for (std::uint32_t o = 0; o < outputs; ++o)
    for (std::uint32_t i = 0; i < inputs; ++i) out[static_cast<std::size_t>(i) * outputs + o] = w[o * inputs + i];
  return out.data();
}

// res (outputs x batch) = or += W x in Eigen's order on SIMD lanes (learner/nets/dense_products.hpp), with W's
// transpose `wt`, x (inputs x batch).
void weights_times(const double* wt, std::uint32_t outputs, std::uint32_t inputs, const Eigen::MatrixXd& x,
                   Eigen::MatrixXd& res, bool accumulate) {
  GemmOperands g;
  g.rows = outputs;
  g.cols = static_cast<std::uint32_t>(x.cols());
  g.depth = inputs;
  g.a = wt;
  g.lda = outputs;
  g.b = x.data();
  g.ldb_k = 1;
  g.ldb_c = inputs;
  g.res = res.data();
  g.accumulate = accumulate;
  eigen_order_gemm(nn::best_simd_level(), g);
}

// Element-wise helpers of the passes: loops GCC vectorises for AVX-512 and AVX2 (target_clones, chosen at load
// time), the same operations per element as Eigen's scalar expressions they replace, so the same bits.

// out = a .* b (n elements): Eigen's cwiseProduct.
IMIN_ELEMENTWISE void multiply_elements(const double* __restrict a, const double* __restrict b, double* __restrict out,
                                        std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * b[i];
}

// sums[o] += the sum over the columns of row o of m (rows x cols, column-major), each row summed as Eigen's
// rowwise().sum() does: from its first element, in column order.
IMIN_ELEMENTWISE void add_row_sums(const double* __restrict m, std::size_t rows, std::size_t cols,
                                   double* __restrict sums, double* __restrict scratch) {
  if (cols == 0) {
    for (std::size_t r = 0; r < rows; ++r) sums[r] += 0.0;
    return;
  }
  for (std::size_t r = 0; r < rows; ++r) scratch[r] = m[r];
  for (std::size_t c = 1; c < cols; ++c)
    for (std::size_t r = 0; r < rows; ++r) scratch[r] = scratch[r] + m[c * rows + r];
  for (std::size_t r = 0; r < rows; ++r) sums[r] += scratch[r];
}

// m (rows x cols, column-major) += b in every column: Eigen's colwise() += b.
IMIN_ELEMENTWISE void add_to_columns(double* __restrict m, const double* __restrict b, std::size_t rows,
                                     std::size_t cols) {
  for (std::size_t c = 0; c < cols; ++c)
    for (std::size_t r = 0; r < rows; ++r) m[c * rows + r] += b[r];
}

// Fixed blocking for Eigen's products (see eigen_blocking), set before main.
constexpr std::ptrdiff_t kL1 = 32 * 1024, kL2 = 256 * 1024, kL3 = 2 * 1024 * 1024;
const bool kBlockingFixed = [] {
  Eigen::setCpuCacheSizes(kL1, kL2, kL3);
  return true;
}();

}  // namespace

double activate_double(nn::Activation kind, double x) {
  switch (kind) {
    case nn::Activation::identity:
      return x;
    case nn::Activation::relu:
      return x > 0.0 ? x : 0.0;
    case nn::Activation::tanh:
      return elementary::tanh(x);
    case nn::Activation::sigmoid:
      return elementary::sigmoid(x);
    case nn::Activation::softplus:
      return elementary::softplus(x);
  }
  return x;
}

EigenBlocking eigen_blocking() {
  (void)kBlockingFixed;
  return {Eigen::l1CacheSize(), Eigen::l2CacheSize(), Eigen::l3CacheSize()};
}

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
  const std::size_t count = layers_.size();
  cache->inputs.resize(count);
  cache->pre_activations.resize(count);
  cache->slopes.resize(count);
  cache->inputs[0] = input;
  for (std::size_t k = 0; k < count; ++k) {
    Eigen::MatrixXd& z = cache->pre_activations[k];
    const LayerShape& l = layers_[k];
    z.resize(l.outputs, input.cols());
    if (gemm_applies(l.outputs, static_cast<std::uint32_t>(input.cols()), l.inputs)) {
      // Eigen's own order on SIMD lanes: the same bits (learner/nets/dense_products.hpp).
      weights_times(transposed(parameters_.data() + offsets_[k], l.outputs, l.inputs, cache->product_scratch),
                    l.outputs, l.inputs, cache->inputs[k], z, false);
    } else {
      z.noalias() = weights(k).transpose() * cache->inputs[k];
    }
    add_to_columns(z.data(), biases(k).data(), l.outputs, static_cast<std::size_t>(z.cols()));
    activate_with_slope(layers_[k].activation, z, k + 1 < count ? cache->inputs[k + 1] : cache->output,
                        cache->slopes[k]);
  }
  return cache->output;
}

const Eigen::MatrixXd* TrainableMlp::backward_pass(const MlpCache& cache, const Eigen::MatrixXd& d_output,
                                                   Eigen::VectorXd* gradient, bool to_input) const {
  cache.d_pre_activations.resize(layers_.size());
  cache.d_inputs.resize(layers_.size());
  const Eigen::MatrixXd* d_h = &d_output;
  for (std::size_t k = layers_.size(); k-- > 0;) {
    const LayerShape& l = layers_[k];
    Eigen::MatrixXd& d_z = cache.d_pre_activations[k];
    d_z.resize(d_h->rows(), d_h->cols());
    multiply_elements(d_h->data(), cache.slopes[k].data(), d_z.data(), static_cast<std::size_t>(d_z.size()));
    // dL/dW (outputs x inputs, row-major in the flat vector) = d_z * input^T; its transpose is column-major
    // (inputs x outputs), which is how the flat vector stores it.
    const auto batch = static_cast<std::uint32_t>(d_z.cols());
    if (gemm_applies(l.inputs, l.outputs, batch)) {
      GemmOperands g;  // d_w (inputs x outputs) += X dz^T, summed over the batch
      g.rows = l.inputs;
      g.cols = l.outputs;
      g.depth = batch;
      g.a = cache.inputs[k].data();
      g.lda = l.inputs;
      g.b = d_z.data();
      g.ldb_k = l.outputs;
      g.ldb_c = 1;
      g.res = gradient->data() + offsets_[k];
      g.accumulate = true;
      eigen_order_gemm(nn::best_simd_level(), g);
    } else {
      Eigen::Map<Eigen::MatrixXd> d_w(gradient->data() + offsets_[k], l.inputs, l.outputs);
      d_w.noalias() += cache.inputs[k] * d_z.transpose();
    }
    Eigen::Map<Eigen::VectorXd> d_b(gradient->data() + offsets_[k] + static_cast<std::size_t>(l.outputs) * l.inputs,
                                    l.outputs);
    cache.product_scratch.resize(std::max<std::size_t>(cache.product_scratch.size(), l.outputs));
    add_row_sums(d_z.data(), l.outputs, static_cast<std::size_t>(d_z.cols()), d_b.data(), cache.product_scratch.data());
    if (k == 0 && !to_input) return nullptr;
    Eigen::MatrixXd& d_in = cache.d_inputs[k];
    d_in.resize(l.inputs, d_z.cols());
    if (gemm_applies(l.inputs, batch, l.outputs)) {
      GemmOperands g;  // d_in (inputs x batch) = W^T dz
      g.rows = l.inputs;
      g.cols = batch;
      g.depth = l.outputs;
      g.a = parameters_.data() + offsets_[k];
      g.lda = l.inputs;
      g.b = d_z.data();
      g.ldb_k = 1;
      g.ldb_c = l.outputs;
      g.res = d_in.data();
      eigen_order_gemm(nn::best_simd_level(), g);
    } else {
      d_in.noalias() = weights(k) * d_z;
    }
    d_h = &d_in;
  }
  return d_h;
}

void TrainableMlp::backward(const MlpCache& cache, const Eigen::MatrixXd& d_output, Eigen::VectorXd* gradient) const {
  backward_pass(cache, d_output, gradient, false);
}

const Eigen::MatrixXd& TrainableMlp::backward_to_input(const MlpCache& cache, const Eigen::MatrixXd& d_output,
                                                       Eigen::VectorXd* gradient) const {
  return *backward_pass(cache, d_output, gradient, true);
}

const Eigen::MatrixXd& TrainableMlp::jvp(const MlpCache& cache, const Eigen::VectorXd& direction) const {
  cache.tangents.resize(layers_.size());
  cache.d_pre_activations.resize(layers_.size());
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const LayerShape& l = layers_[k];
    const Eigen::Map<const Eigen::MatrixXd> v_w(direction.data() + offsets_[k], l.inputs, l.outputs);
    const Eigen::Map<const Eigen::VectorXd> v_b(
        direction.data() + offsets_[k] + static_cast<std::size_t>(l.outputs) * l.inputs, l.outputs);
    Eigen::MatrixXd& d_z = cache.d_pre_activations[k];  // the pre-activation's tangent
    d_z.resize(l.outputs, cache.inputs[k].cols());
    if (gemm_applies(l.outputs, static_cast<std::uint32_t>(d_z.cols()), l.inputs)) {
      // Eigen's own order on SIMD lanes: the same bits (learner/nets/dense_products.hpp).
      weights_times(transposed(direction.data() + offsets_[k], l.outputs, l.inputs, cache.product_scratch), l.outputs,
                    l.inputs, cache.inputs[k], d_z, false);
      if (k > 0) {  // the input does not move
        weights_times(transposed(parameters_.data() + offsets_[k], l.outputs, l.inputs, cache.product_scratch),
                      l.outputs, l.inputs, cache.tangents[k - 1], d_z, true);
      }
    } else {
      d_z.noalias() = v_w.transpose() * cache.inputs[k];
      if (k > 0) d_z.noalias() += weights(k).transpose() * cache.tangents[k - 1];  // the input does not move
    }
    add_to_columns(d_z.data(), v_b.data(), l.outputs, static_cast<std::size_t>(d_z.cols()));
    cache.tangents[k].resize(d_z.rows(), d_z.cols());
    multiply_elements(d_z.data(), cache.slopes[k].data(), cache.tangents[k].data(),
                      static_cast<std::size_t>(d_z.size()));
  }
  return cache.tangents.back();
}

TrainableMlp initial_trainable_mlp(const std::vector<std::uint32_t>& widths, nn::Activation hidden, std::uint64_t seed,
                                   std::uint64_t stream) {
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
      mlp.parameters()[static_cast<Eigen::Index>(mlp.weight_offset(k) + j)] =
          sd * kernel::random::standard_normal(random);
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
      out.weights[k].push_back(
          static_cast<float>(mlp.parameters()[static_cast<Eigen::Index>(mlp.weight_offset(k) + j)]));
    }
    for (std::uint32_t o = 0; o < layers[k].outputs; ++o) out.biases[k].push_back(static_cast<float>(mlp.biases(k)[o]));
  }
  for (std::size_t k = 0; k < layers.size(); ++k) {
    out.layers.push_back(
        {layers[k].inputs, layers[k].outputs, out.weights[k].data(), out.biases[k].data(), layers[k].activation});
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
    for (std::size_t j = 0; j < n; ++j)
      out.parameters()[static_cast<Eigen::Index>(out.weight_offset(k) + j)] = l.weights[j];
    for (std::uint32_t o = 0; o < l.outputs; ++o) {
      out.parameters()[static_cast<Eigen::Index>(out.weight_offset(k) + n + o)] = l.bias[o];
    }
  }
  return out;
}

}  // namespace learner
