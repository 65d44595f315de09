#include "learner/nets/indnet.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "elementary/activations.hpp"
#include "learner/nets/discriminator.hpp"
#include "learner/optim/shuffle.hpp"
#include "learner/streams.hpp"

namespace learner {
namespace {

constexpr int K = kDrivingPointSize;

// Entry (o, i) of layer 0's weights in the flat vector (row-major outputs x inputs).
std::size_t first_layer_weight(const TrainableMlp& mlp, std::size_t o, std::size_t i) {
  return mlp.weight_offset(0) + o * mlp.layers()[0].inputs + i;
}

// Unit o's bias in layer 0 (the biases follow the weights).
std::size_t first_layer_bias(const TrainableMlp& mlp, std::size_t o) {
  return mlp.weight_offset(0) + static_cast<std::size_t>(mlp.layers()[0].inputs) * mlp.layers()[0].outputs + o;
}

// Whether layer 0's weight (o, i) is trained: inside one of the two embedding blocks.
bool embedding_entry(std::size_t o, std::size_t i, std::size_t m) {
  return (o < m && i < static_cast<std::size_t>(K)) ||
         (o >= m && o < 2 * m && i >= static_cast<std::size_t>(K) && i < static_cast<std::size_t>(2 * K));
}

// The value layer 0's fixed weight (o, i) must have: 1 where a time input passes through, else 0.
double structural_value(std::size_t o, std::size_t i, std::size_t m) {
  return o >= 2 * m && i == 2 * static_cast<std::size_t>(K) + (o - 2 * m) ? 1.0 : 0.0;
}

}  // namespace

InDNet::InDNet(const InDNetOptions& options, std::uint64_t seed) {
  const std::uint32_t in = static_cast<std::uint32_t>(interpolator_input_size(options.gap_input));
  const std::uint32_t times = in - 2 * K;
  const std::uint32_t m = options.embedding;
  std::vector<std::uint32_t> widths = {in, 2 * m + times};
  widths.insert(widths.end(), options.interpolator_hidden.begin(), options.interpolator_hidden.end());
  widths.push_back(K);
  const TrainableMlp drawn = initial_trainable_mlp(widths, nn::Activation::relu, seed, streams::kInterpolatorInit);
  std::vector<LayerShape> shapes = drawn.layers();
  shapes.back().activation = nn::Activation::tanh;
  interpolator_ = TrainableMlp(shapes);
  interpolator_.parameters() = drawn.parameters();
  mask_ = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(interpolator_.parameter_count()));
  // Layer 0: the embeddings' blocks keep their draws, rescaled from fan-in `in` to their own fan-in K; the rest is
  // the fixed structure.
  const double rescale = std::sqrt(static_cast<double>(in) / K);
  for (std::size_t o = 0; o < 2 * m + times; ++o) {
    for (std::size_t i = 0; i < in; ++i) {
      const std::size_t at = first_layer_weight(interpolator_, o, i);
      if (embedding_entry(o, i, m)) {
        interpolator_.parameters()[static_cast<Eigen::Index>(at)] *= rescale;
      } else {
        interpolator_.parameters()[static_cast<Eigen::Index>(at)] = structural_value(o, i, m);
        mask_[static_cast<Eigen::Index>(at)] = 0.0;
      }
    }
    if (o >= 2 * m) {  // a pass-through unit's bias
      const std::size_t at = first_layer_bias(interpolator_, o);
      interpolator_.parameters()[static_cast<Eigen::Index>(at)] = 0.0;
      mask_[static_cast<Eigen::Index>(at)] = 0.0;
    }
  }
  std::vector<std::uint32_t> d_widths = {static_cast<std::uint32_t>(K)};
  d_widths.insert(d_widths.end(), options.discriminator_hidden.begin(), options.discriminator_hidden.end());
  d_widths.push_back(1);
  discriminator_ = initial_trainable_mlp(d_widths, nn::Activation::relu, seed, streams::kInDNetDiscriminatorInit);
}

Eigen::MatrixXd InDNet::interpolate(const Eigen::MatrixXd& inputs) const {
  MlpCache cache;
  return interpolator_.forward(inputs, &cache);
}

std::string interpolator_structure_error(const TrainableMlp& mlp) {
  const std::vector<LayerShape>& l = mlp.layers();
  if (l.size() < 2) return "has " + std::to_string(l.size()) + " layers; an interpolator has at least 2";
  const std::uint32_t in = l[0].inputs;
  if (in != static_cast<std::uint32_t>(interpolator_input_size(false)) &&
      in != static_cast<std::uint32_t>(interpolator_input_size(true))) {
    return "takes " + std::to_string(in) + " inputs; an interpolator takes " +
           std::to_string(interpolator_input_size(false)) + " or " + std::to_string(interpolator_input_size(true));
  }
  if (l.back().outputs != static_cast<std::uint32_t>(K) || l.back().activation != nn::Activation::tanh) {
    return "does not end in " + std::to_string(K) + " tanh outputs, as an interpolator does";
  }
  const std::uint32_t times = in - 2 * K;
  if (l[0].activation != nn::Activation::relu || l[0].outputs <= times || (l[0].outputs - times) % 2 != 0) {
    return "has a first layer that is not two ReLU embeddings and the time inputs";
  }
  const std::size_t m = (l[0].outputs - times) / 2;
  for (std::size_t o = 0; o < l[0].outputs; ++o) {
    for (std::size_t i = 0; i < in; ++i) {
      if (embedding_entry(o, i, m)) continue;
      if (mlp.parameters()[static_cast<Eigen::Index>(first_layer_weight(mlp, o, i))] != structural_value(o, i, m)) {
        return "has a first layer whose weight (" + std::to_string(o) + ", " + std::to_string(i) +
               ") breaks the embeddings' block structure";
      }
    }
    if (o >= 2 * m && mlp.parameters()[static_cast<Eigen::Index>(first_layer_bias(mlp, o))] != 0.0) {
      return "has a first layer whose time unit " + std::to_string(o) + " has a bias; it passes a time through";
    }
  }
  return "";
}

InDNetLoss indnet_loss(const InDNet& net, const InDNetBatch& batch, const InDNetOptions& options,
                       Eigen::VectorXd* interpolator_gradient, Eigen::VectorXd* discriminator_gradient) {
  const Eigen::Index n_t = batch.examples.cols(), n_q = batch.expert_gaps.cols();
  const Eigen::Index n_o = batch.expert_points.cols(), n_g = batch.generated.cols();
  const double lambda = options.lambda;
  // One interpolator pass over the generated examples and the expert gaps.
  Eigen::MatrixXd x(net.interpolator().inputs(), n_t + n_q);
  x.leftCols(n_t) = batch.examples;
  x.rightCols(n_q) = batch.expert_gaps;
  MlpCache interpolator_cache;
  const Eigen::MatrixXd& y = net.interpolator().forward(x, &interpolator_cache);
  InDNetLoss loss;
  Eigen::MatrixXd d_y = Eigen::MatrixXd::Zero(K, n_t + n_q);
  if (n_t > 0) {
    const Eigen::MatrixXd error = y.leftCols(n_t) - batch.answers;
    const double count = static_cast<double>(n_t) * K;
    loss.interpolation = error.squaredNorm() / count;
    d_y.leftCols(n_t) = (2.0 * lambda / count) * error;
  }
  // One discriminator pass over the expert class (interpolated, then observed) and the generated class.
  Eigen::MatrixXd d_input(K, n_q + n_o + n_g);
  d_input.leftCols(n_q) = y.rightCols(n_q);
  d_input.middleCols(n_q, n_o) = batch.expert_points;
  d_input.rightCols(n_g) = batch.generated;
  MlpCache discriminator_cache;
  const Eigen::MatrixXd& z = net.discriminator().forward(d_input, &discriminator_cache);
  Eigen::MatrixXd d_z(1, z.cols());
  const Eigen::Index n_e = n_q + n_o;
  double expert_total = 0.0, generated_total = 0.0;
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    if (s < n_e) {  // label 1: softplus(-z), d/dz = sigmoid(z) - 1
      expert_total += elementary::softplus(-z(0, s));
      d_z(0, s) = (1.0 - lambda) * 0.5 * (elementary::sigmoid(z(0, s)) - 1.0) / static_cast<double>(n_e);
    } else {  // label 0: softplus(z), d/dz = sigmoid(z)
      generated_total += elementary::softplus(z(0, s));
      d_z(0, s) = (1.0 - lambda) * 0.5 * elementary::sigmoid(z(0, s)) / static_cast<double>(n_g);
    }
  }
  loss.discrimination = (n_e > 0 ? 0.5 * expert_total / static_cast<double>(n_e) : 0.0) +
                        (n_g > 0 ? 0.5 * generated_total / static_cast<double>(n_g) : 0.0);
  loss.total = lambda * loss.interpolation + (1.0 - lambda) * loss.discrimination;
  Eigen::VectorXd unused;
  Eigen::VectorXd* d_gradient = discriminator_gradient;
  if (d_gradient == nullptr) {
    unused = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.discriminator().parameter_count()));
    d_gradient = &unused;
  }
  if (discriminator_gradient != nullptr || interpolator_gradient != nullptr) {
    const Eigen::MatrixXd& d_points = net.discriminator().backward_to_input(discriminator_cache, d_z, d_gradient);
    if (options.discrimination_into_interpolator) d_y.rightCols(n_q) = d_points.leftCols(n_q);
  }
  if (interpolator_gradient != nullptr) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(interpolator_gradient->size());
    net.interpolator().backward(interpolator_cache, d_y, &g);
    *interpolator_gradient += g.cwiseProduct(net.interpolator_mask());
  }
  return loss;
}

InterpolationError interpolation_error(const InDNet& net, const InterpolationSet& set) {
  InterpolationError e;
  e.examples = set.size();
  if (set.size() == 0) return e;
  const Eigen::MatrixXd error = net.interpolate(set.inputs) - set.targets;
  const double n = static_cast<double>(set.size());
  e.rmse = std::sqrt(error.squaredNorm() / (n * K));
  // The speed entry: normalised over [0, 1.5] x 20 m/s, so one normalised unit is 15 m/s.
  const double unit = 0.5 * driving_point_range(1) * kernel::kSpeedNormalisation;
  e.speed_rmse_mps = unit * std::sqrt(error.row(1).squaredNorm() / n);
  return e;
}

InDNetReport train_indnet(InDNet& net, Adam& interpolator_adam, Adam& discriminator_adam,
                          const Eigen::MatrixXd& generated, const InterpolationSet& examples,
                          const Eigen::MatrixXd& expert_gaps, const Eigen::MatrixXd& expert_points,
                          const InDNetOptions& options, kernel::random::RandomStream& shuffle) {
  InDNetReport report;
  report.before = interpolation_error(net, examples);
  const std::size_t n_g = static_cast<std::size_t>(generated.cols());
  const std::size_t n_t = examples.size();
  const std::size_t n_q = static_cast<std::size_t>(expert_gaps.cols());
  const std::size_t n_o = options.observed_expert ? static_cast<std::size_t>(expert_points.cols()) : 0;
  const std::size_t n_e = n_q + n_o;
  if (n_g == 0) return report;
  const std::size_t size = static_cast<std::size_t>(std::max(options.minibatch, 1));
  std::vector<std::size_t> g_order = identity_order(n_g), t_order = identity_order(n_t), e_order = identity_order(n_e);
  shuffle_in_place(t_order, shuffle);
  shuffle_in_place(e_order, shuffle);
  std::size_t t_at = 0, e_at = 0;
  // With a fixed observed share, the two parts of the expert class cycle apart (only then drawn, so that the pooled
  // default draws exactly as before).
  const bool split = options.observed_share >= 0.0 && n_e > 0;
  std::vector<std::size_t> q_order, o_order;
  std::size_t q_at = 0, o_at = 0;
  if (split) {
    q_order = identity_order(n_q);
    o_order = identity_order(n_o);
    shuffle_in_place(q_order, shuffle);
    shuffle_in_place(o_order, shuffle);
  }
  // The next index of a cycle, reshuffled whenever it starts again.
  const auto next = [&shuffle](std::vector<std::size_t>& order, std::size_t& at) {
    if (at == order.size()) {
      shuffle_in_place(order, shuffle);
      at = 0;
    }
    return order[at++];
  };
  InDNetBatch batch;
  Eigen::VectorXd g_int(static_cast<Eigen::Index>(net.interpolator().parameter_count()));
  Eigen::VectorXd g_disc(static_cast<Eigen::Index>(net.discriminator().parameter_count()));
  std::vector<std::size_t> gaps, observed;
  // Epochs of the generated points, or a fixed number of steps; a minibatch ends where its cycle does.
  const std::uint64_t per_cycle = (n_g + size - 1) / size;
  const std::uint64_t steps = options.steps > 0 ? static_cast<std::uint64_t>(options.steps)
                                                : static_cast<std::uint64_t>(std::max(options.epochs, 0)) * per_cycle;
  std::size_t g_at = n_g;
  InDNetLoss sum;
  std::size_t batches = 0;
  for (std::uint64_t step = 0; step < steps; ++step) {
    if (g_at == n_g) {  // a new cycle of the generated points, in a new order
      shuffle_in_place(g_order, shuffle);
      g_at = 0;
      sum = InDNetLoss{};
      batches = 0;
    }
    const std::size_t start = g_at;
    {
      const std::size_t m = std::min(size, n_g - start);
      g_at += m;
      const std::size_t m_t = std::min(m, n_t), m_e = std::min(m, n_e);
      batch.generated.resize(K, static_cast<Eigen::Index>(m));
      for (std::size_t k = 0; k < m; ++k) {
        batch.generated.col(static_cast<Eigen::Index>(k)) =
            generated.col(static_cast<Eigen::Index>(g_order[start + k]));
      }
      batch.examples.resize(examples.inputs.rows(), static_cast<Eigen::Index>(m_t));
      batch.answers.resize(K, static_cast<Eigen::Index>(m_t));
      for (std::size_t k = 0; k < m_t; ++k) {
        const auto c = static_cast<Eigen::Index>(next(t_order, t_at));
        batch.examples.col(static_cast<Eigen::Index>(k)) = examples.inputs.col(c);
        batch.answers.col(static_cast<Eigen::Index>(k)) = examples.targets.col(c);
      }
      gaps.clear();
      observed.clear();
      if (split) {  // a fixed share from each part's own cycle
        const std::size_t m_o =
            n_q == 0
                ? m
                : (n_o == 0 ? 0
                            : static_cast<std::size_t>(std::llround(options.observed_share * static_cast<double>(m))));
        for (std::size_t k = 0; k < m_o; ++k) observed.push_back(next(o_order, o_at));
        for (std::size_t k = m_o; k < m && n_q > 0; ++k) gaps.push_back(next(q_order, q_at));
      } else {
        for (std::size_t k = 0; k < m_e; ++k) {
          const std::size_t e = next(e_order, e_at);
          (e < n_q ? gaps : observed).push_back(e < n_q ? e : e - n_q);
        }
      }
      batch.expert_gaps.resize(expert_gaps.rows(), static_cast<Eigen::Index>(gaps.size()));
      for (std::size_t k = 0; k < gaps.size(); ++k) {
        batch.expert_gaps.col(static_cast<Eigen::Index>(k)) = expert_gaps.col(static_cast<Eigen::Index>(gaps[k]));
      }
      batch.expert_points.resize(K, static_cast<Eigen::Index>(observed.size()));
      for (std::size_t k = 0; k < observed.size(); ++k) {
        batch.expert_points.col(static_cast<Eigen::Index>(k)) =
            expert_points.col(static_cast<Eigen::Index>(observed[k]));
      }
      g_int.setZero();
      g_disc.setZero();
      const InDNetLoss l = indnet_loss(net, batch, options, &g_int, &g_disc);
      interpolator_adam.step(net.interpolator().parameters(), g_int);
      discriminator_adam.step(net.discriminator().parameters(), g_disc);
      ++report.steps;
      sum.total += l.total;
      sum.interpolation += l.interpolation;
      sum.discrimination += l.discrimination;
      ++batches;
    }
    const double b = static_cast<double>(std::max<std::size_t>(batches, 1));
    report.loss = {sum.total / b, sum.interpolation / b, sum.discrimination / b};
  }
  report.after = interpolation_error(net, examples);
  // Accuracies over every sample of each class; the expert class also by its two parts, the interpolated points
  // and the observed ones (scored even when they are kept out of training, to show whether D tells real expert
  // points from generated ones).
  const auto called_expert = [&net](const Eigen::MatrixXd& points) {
    std::size_t count = 0;
    for (double d : discriminator_probabilities(net.discriminator(), points)) count += d > 0.5 ? 1 : 0;
    return count;
  };
  const auto share = [](std::size_t part, std::size_t whole) {
    return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
  };
  const std::size_t n_observed = static_cast<std::size_t>(expert_points.cols());
  const std::size_t right_q = n_q > 0 ? called_expert(net.interpolate(expert_gaps)) : 0;
  const std::size_t right_o = n_observed > 0 ? called_expert(expert_points) : 0;
  report.generated_accuracy = share(n_g - called_expert(generated), n_g);
  report.interpolated_accuracy = share(right_q, n_q);
  report.observed_accuracy = share(right_o, n_observed);
  report.expert_accuracy = share(right_q + (n_o > 0 ? right_o : 0), n_e);
  return report;
}

}  // namespace learner
