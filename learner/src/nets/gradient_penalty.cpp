#include "learner/nets/gradient_penalty.hpp"

#include <vector>

#include "elementary/activations.hpp"
#include "hal/fatal.hpp"

namespace learner {
namespace {

// The activation's second derivative at the cached pre-activations `z`, from its value `h` and slope `s` there.
Eigen::MatrixXd second_slopes(nn::Activation kind, const Eigen::MatrixXd& z, const Eigen::MatrixXd& h,
                              const Eigen::MatrixXd& s) {
  switch (kind) {
    case nn::Activation::identity:
    case nn::Activation::relu:
      return Eigen::MatrixXd::Zero(z.rows(), z.cols());
    case nn::Activation::tanh:  // s = 1 - h^2, s' = -2 h s
      return -2.0 * h.cwiseProduct(s);
    case nn::Activation::sigmoid:  // s = h (1 - h), s' = s (1 - 2 h)
      return s.cwiseProduct((1.0 - 2.0 * h.array()).matrix());
    case nn::Activation::softplus:  // s = sigmoid(z), s' = s (1 - s)
      return s.cwiseProduct((1.0 - s.array()).matrix());
  }
  return Eigen::MatrixXd::Zero(z.rows(), z.cols());
}

// The backward pass of one output to the input, keeping u[k] = d f / d z_k (outputs_k x samples) and
// e[k] = d f / d h_k, the derivative with respect to layer k's input (e[0] is the input gradient).
void input_backward(const TrainableMlp& net, const MlpCache& cache, std::vector<Eigen::MatrixXd>& u,
                    std::vector<Eigen::MatrixXd>& e) {
  const std::size_t count = net.layers().size();
  u.resize(count);
  e.resize(count);
  for (std::size_t k = count; k-- > 0;) {
    u[k] = k + 1 == count ? cache.slopes[k] : cache.slopes[k].cwiseProduct(e[k + 1]);
    e[k].noalias() = net.weights(k) * u[k];
  }
}

}  // namespace

Eigen::MatrixXd input_gradient(const TrainableMlp& net, const Eigen::MatrixXd& points) {
  IMIN_ASSERT(net.outputs() == 1, "the input gradient of a one-output network");
  MlpCache cache;
  net.forward(points, &cache);
  std::vector<Eigen::MatrixXd> u, e;
  input_backward(net, cache, u, e);
  return e[0];
}

double input_gradient_penalty(const TrainableMlp& net, const Eigen::MatrixXd& points, double weight,
                              Eigen::VectorXd* gradient, MlpCache* scratch) {
  IMIN_ASSERT(net.outputs() == 1, "the gradient penalty of a one-output network");
  const Eigen::Index n = points.cols();
  if (n == 0) return 0.0;
  MlpCache local;
  MlpCache& cache = scratch != nullptr ? *scratch : local;
  net.forward(points, &cache);
  std::vector<Eigen::MatrixXd> u, e;
  input_backward(net, cache, u, e);
  const std::size_t count = net.layers().size();
  // The penalty, and its derivative with respect to the input gradient g = e[0]: 2 (|g| - 1) g / |g| / n.
  double total = 0.0;
  Eigen::MatrixXd e_bar(e[0].rows(), n);
  for (Eigen::Index s = 0; s < n; ++s) {
    const double norm = e[0].col(s).norm();
    total += (norm - 1.0) * (norm - 1.0);
    if (norm > 0.0) {
      e_bar.col(s) = (2.0 * (norm - 1.0) / (norm * static_cast<double>(n))) * e[0].col(s);
    } else {
      e_bar.col(s).setZero();
    }
  }
  if (gradient == nullptr) return total / static_cast<double>(n);
  // Reverse through the backward pass, from the input up: e_k = W_k^T u_k, u_k = s_k * e_(k+1) (u of the last layer
  // is its slope). Each slope s_k = act'(z_k) hands z_k the adjoint z_direct[k] = (u_bar_k * e_(k+1)) * act''(z_k).
  std::vector<Eigen::MatrixXd> z_direct(count);
  for (std::size_t k = 0; k < count; ++k) {
    const LayerShape& l = net.layers()[k];
    Eigen::Map<Eigen::MatrixXd> d_w(gradient->data() + net.weight_offset(k), l.inputs, l.outputs);
    d_w.noalias() += weight * (e_bar * u[k].transpose());  // W_bar = u e_bar^T, stored transposed
    const Eigen::MatrixXd u_bar = net.weights(k).transpose() * e_bar;
    const Eigen::MatrixXd& h = k + 1 < count ? cache.inputs[k + 1] : cache.output;
    const Eigen::MatrixXd act2 = second_slopes(l.activation, cache.pre_activations[k], h, cache.slopes[k]);
    if (k + 1 < count) {
      z_direct[k] = u_bar.cwiseProduct(e[k + 1]).cwiseProduct(act2);
      e_bar = u_bar.cwiseProduct(cache.slopes[k]);
    } else {
      z_direct[k] = u_bar.cwiseProduct(act2);
    }
  }
  // Then the forward pass's reverse mode with those adjoints injected at every pre-activation.
  Eigen::MatrixXd z_bar;
  for (std::size_t k = count; k-- > 0;) {
    const LayerShape& l = net.layers()[k];
    if (k + 1 == count) {
      z_bar = z_direct[k];
    } else {
      const Eigen::MatrixXd up = net.weights(k + 1) * z_bar;  // d / d h_(k+1)
      z_bar = z_direct[k] + up.cwiseProduct(cache.slopes[k]);
    }
    Eigen::Map<Eigen::MatrixXd> d_w(gradient->data() + net.weight_offset(k), l.inputs, l.outputs);
    d_w.noalias() += weight * (cache.inputs[k] * z_bar.transpose());
    Eigen::Map<Eigen::VectorXd> d_b(
        gradient->data() + net.weight_offset(k) + static_cast<std::size_t>(l.outputs) * l.inputs, l.outputs);
    d_b += weight * z_bar.rowwise().sum();
  }
  return total / static_cast<double>(n);
}

}  // namespace learner
