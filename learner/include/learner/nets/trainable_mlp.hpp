// TrainableMlp: a multilayer perceptron in double precision for training (DESIGN.md section 5): dense layers with
// identity, ReLU, tanh, sigmoid or softplus, all parameters in one flat vector (per layer its weights, row-major
// outputs x inputs, then its biases), a forward pass over a batch that caches what the derivatives need, reverse
// mode (J^T u: gradients of a loss) and forward mode (J v: the change of the outputs along a parameter direction).
// Batches are matrices with one sample per column. Conversion to and from the float32 networks of nn/ lets a
// trained network be written as an .imn model and run by the kernel's policy driver.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "learner/nets/float_mlp.hpp"
#include "nn/activation.hpp"
#include "nn/mlp.hpp"

namespace learner {

// The activation of `x` in double precision, from elementary/ (the same bits on every machine): what training
// computes, and the exact value the int16 quantizer measures its tables against.
double activate_double(nn::Activation kind, double x);

// One layer's shape and activation.
struct LayerShape {
  std::uint32_t inputs = 0;
  std::uint32_t outputs = 0;
  nn::Activation activation = nn::Activation::identity;
};

// What a forward pass keeps for the derivatives: per layer its input, its pre-activation and the activation's
// slope there (units x batch); and the scratch of backward() and jvp(). A cache passed again to forward() with a
// batch of the same size reuses all of its memory, so a training loop that keeps its caches does not allocate
// per pass. One cache serves one thread at a time.
struct MlpCache {
  std::vector<Eigen::MatrixXd> inputs;
  std::vector<Eigen::MatrixXd> pre_activations;
  std::vector<Eigen::MatrixXd> slopes;
  Eigen::MatrixXd output;
  // Per layer, so that no buffer changes size between calls: jvp's tangents of each layer's output, backward's
  // derivatives with respect to each layer's pre-activation and input.
  mutable std::vector<Eigen::MatrixXd> tangents;
  mutable std::vector<Eigen::MatrixXd> d_pre_activations;
  mutable std::vector<Eigen::MatrixXd> d_inputs;
  // The SIMD products' scratch (a layer's weights transposed; learner/nets/dense_products.hpp).
  mutable std::vector<double> product_scratch;
};

// An MLP whose parameters are one vector.
class TrainableMlp {
 public:
  TrainableMlp() = default;
  // A network of `layers` (each layer's inputs equal to the outputs of the one before) with all parameters zero.
  explicit TrainableMlp(std::vector<LayerShape> layers);

  // The layers.
  const std::vector<LayerShape>& layers() const { return layers_; }
  // Inputs of the first layer and outputs of the last.
  std::uint32_t inputs() const { return layers_.front().inputs; }
  std::uint32_t outputs() const { return layers_.back().outputs; }
  // Number of parameters: sum over layers of outputs x (inputs + 1).
  std::size_t parameter_count() const { return static_cast<std::size_t>(parameters_.size()); }
  // The flat parameter vector (read and write).
  Eigen::VectorXd& parameters() { return parameters_; }
  const Eigen::VectorXd& parameters() const { return parameters_; }
  // Offset of layer k's weights in the flat vector; its biases follow them.
  std::size_t weight_offset(std::size_t k) const { return offsets_[k]; }
  // Layer k's weights transposed (inputs x outputs: the row-major outputs x inputs block of the flat vector read
  // column-major) and its biases, as views of the flat vector; weights(k).transpose() is W.
  Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> weights(std::size_t k) const;
  Eigen::Map<const Eigen::VectorXd> biases(std::size_t k) const;

  // The outputs (outputs x batch) for `input` (inputs x batch), keeping what backward() and jvp() need in `cache`.
  const Eigen::MatrixXd& forward(const Eigen::MatrixXd& input, MlpCache* cache) const;
  // Adds J^T d_output to `gradient` (parameter_count entries): the gradient of a loss whose derivative with
  // respect to the outputs of the cached forward pass is `d_output` (outputs x batch), summed over the batch.
  void backward(const MlpCache& cache, const Eigen::MatrixXd& d_output, Eigen::VectorXd* gradient) const;
  // The same, also returning the derivative with respect to the input (inputs x batch; valid until the cache is
  // used again).
  const Eigen::MatrixXd& backward_to_input(const MlpCache& cache, const Eigen::MatrixXd& d_output,
                                           Eigen::VectorXd* gradient) const;
  // J v: the derivative of the cached outputs (outputs x batch) along the parameter direction `direction`
  // (valid until the cache is used again).
  const Eigen::MatrixXd& jvp(const MlpCache& cache, const Eigen::VectorXd& direction) const;

 private:
  const Eigen::MatrixXd* backward_pass(const MlpCache& cache, const Eigen::MatrixXd& d_output,
                                       Eigen::VectorXd* gradient, bool to_input) const;
  std::vector<LayerShape> layers_;
  std::vector<std::size_t> offsets_;
  Eigen::VectorXd parameters_;
};

// The cache sizes Eigen's matrix products block for, fixed for every machine (set when the learner is loaded):
// Eigen would otherwise read them from the processor, and a product's blocking, hence the order of its sums,
// would depend on the machine. Returns the L1, L2 and L3 sizes in force, bytes.
struct EigenBlocking {
  std::ptrdiff_t l1 = 0, l2 = 0, l3 = 0;
};
EigenBlocking eigen_blocking();

// A network of the given widths with `hidden` activations on every layer but the last (identity); weights drawn
// N(0, 1 / fan_in) from RandomStream(seed, stream) in layer, row, column order; biases 0.
TrainableMlp initial_trainable_mlp(const std::vector<std::uint32_t>& widths, nn::Activation hidden, std::uint64_t seed,
                                   std::uint64_t stream);

// The float32 network of nn/ with the same layers, parameters rounded to nearest (for .imn files and inference).
FloatMlp to_float_mlp(const TrainableMlp& mlp);

// A trainable network with the layers and (widened) parameters of a float32 network.
TrainableMlp from_float_mlp(const nn::MlpF32& mlp);

}  // namespace learner
