#include "learner/nets/discriminator.hpp"

#include <algorithm>

#include "elementary/activations.hpp"
#include "elementary/exponential.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/nets/gradient_penalty.hpp"
#include "learner/optim/shuffle.hpp"

namespace learner {
namespace {

// Mean BCE of one class (label 1 or 0) over the columns of `inputs`, and the fraction it gets right.
void class_loss(const TrainableMlp& discriminator, const Eigen::MatrixXd& inputs, double label, double* loss,
                double* accuracy) {
  MlpCache cache;
  const Eigen::MatrixXd& z = discriminator.forward(inputs, &cache);
  double total = 0.0;
  std::size_t right = 0;
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    total += label > 0.5 ? elementary::softplus(-z(0, s)) : elementary::softplus(z(0, s));
    right += (label > 0.5) == (z(0, s) > 0.0) ? 1 : 0;
  }
  const auto n = static_cast<double>(std::max<Eigen::Index>(z.cols(), 1));
  *loss = total / n;
  *accuracy = static_cast<double>(right) / n;
}

}  // namespace

Eigen::MatrixXd state_action_inputs(const Eigen::MatrixXd& observations, const std::vector<double>& actions) {
  Eigen::MatrixXd inputs(observations.rows() + 1, observations.cols());
  inputs.topRows(observations.rows()) = observations;
  for (Eigen::Index s = 0; s < observations.cols(); ++s)
    inputs(observations.rows(), s) = actions[static_cast<std::size_t>(s)];
  return inputs;
}

double discriminator_loss(const TrainableMlp& discriminator, const DiscriminatorBatch& batch, Eigen::VectorXd* gradient,
                          MlpCache* scratch) {
  MlpCache local;
  MlpCache& cache = scratch != nullptr ? *scratch : local;
  const Eigen::MatrixXd& z = discriminator.forward(batch.inputs, &cache);
  const auto n = static_cast<double>(z.cols());
  double total = 0.0;
  Eigen::MatrixXd d_z(1, gradient != nullptr ? z.cols() : 0);
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    const double y = batch.labels[static_cast<std::size_t>(s)];
    // -y log sigmoid(z) - (1 - y) log sigmoid(-z) = y softplus(-z) + (1 - y) softplus(z); d/dz = sigmoid(z) - y.
    total += y * elementary::softplus(-z(0, s)) + (1.0 - y) * elementary::softplus(z(0, s));
    if (gradient != nullptr) d_z(0, s) = (elementary::sigmoid(z(0, s)) - y) / n;
  }
  if (gradient != nullptr) discriminator.backward(cache, d_z, gradient);
  return total / n;
}

double discriminator_loss(const TrainableMlp& discriminator, const DiscriminatorBatch& batch,
                          const DiscriminatorRegularisers& regularisers, Eigen::VectorXd* gradient, MlpCache* scratch) {
  const bool plain = regularisers.objective == DiscriminatorObjective::cross_entropy &&
                     regularisers.entropy_bonus == 0.0 && regularisers.gradient_penalty == 0.0;
  if (plain) return discriminator_loss(discriminator, batch, gradient, scratch);
  MlpCache local;
  MlpCache& cache = scratch != nullptr ? *scratch : local;
  const Eigen::MatrixXd& z = discriminator.forward(batch.inputs, &cache);
  const Eigen::Index n = z.cols();
  double experts = 0.0;
  for (const double y : batch.labels) experts += y;
  const double generated = static_cast<double>(n) - experts;
  double total = 0.0;
  Eigen::MatrixXd d_z(1, gradient != nullptr ? n : 0);
  const double c = regularisers.entropy_bonus;
  for (Eigen::Index s = 0; s < n; ++s) {
    const double y = batch.labels[static_cast<std::size_t>(s)];
    const double zs = z(0, s);
    double loss = 0.0, slope = 0.0;
    if (regularisers.objective == DiscriminatorObjective::cross_entropy) {
      loss = (y * elementary::softplus(-zs) + (1.0 - y) * elementary::softplus(zs)) / static_cast<double>(n);
      slope = (elementary::sigmoid(zs) - y) / static_cast<double>(n);
    } else if (y > 0.5) {  // the critic: mean generated score - mean expert score
      loss = -zs / std::max(experts, 1.0);
      slope = -1.0 / std::max(experts, 1.0);
    } else {
      loss = zs / std::max(generated, 1.0);
      slope = 1.0 / std::max(generated, 1.0);
    }
    if (c != 0.0) {
      // H(p) = p softplus(-z) + (1 - p) softplus(z) for p = sigmoid(z); dH/dz = -z p (1 - p).
      const double p = elementary::sigmoid(zs);
      loss -= c * (p * elementary::softplus(-zs) + (1.0 - p) * elementary::softplus(zs)) / static_cast<double>(n);
      slope += c * zs * p * (1.0 - p) / static_cast<double>(n);
    }
    total += loss;
    if (gradient != nullptr) d_z(0, s) = slope;
  }
  if (gradient != nullptr) discriminator.backward(cache, d_z, gradient);
  if (regularisers.gradient_penalty != 0.0 && batch.interpolates.cols() > 0) {
    total += regularisers.gradient_penalty *
             input_gradient_penalty(discriminator, batch.interpolates, regularisers.gradient_penalty, gradient);
  }
  return total;
}

std::vector<double> discriminator_probabilities(const TrainableMlp& discriminator, const Eigen::MatrixXd& inputs) {
  MlpCache cache;
  const Eigen::MatrixXd& z = discriminator.forward(inputs, &cache);
  std::vector<double> d(static_cast<std::size_t>(z.cols()));
  for (Eigen::Index s = 0; s < z.cols(); ++s) d[static_cast<std::size_t>(s)] = elementary::sigmoid(z(0, s));
  return d;
}

double gail_reward_of_logit(double z) { return -elementary::log(elementary::sigmoid(-z) + kRewardEpsilon); }

std::vector<double> gail_rewards(const TrainableMlp& discriminator, const Eigen::MatrixXd& inputs) {
  MlpCache cache;
  const Eigen::MatrixXd& z = discriminator.forward(inputs, &cache);
  std::vector<double> r(static_cast<std::size_t>(z.cols()));
  for (Eigen::Index s = 0; s < z.cols(); ++s) r[static_cast<std::size_t>(s)] = gail_reward_of_logit(z(0, s));
  return r;
}

void discriminator_accuracies(const TrainableMlp& discriminator, const Eigen::MatrixXd& expert,
                              const Eigen::MatrixXd& generated, double* expert_accuracy, double* generated_accuracy) {
  double ignored = 0.0;
  class_loss(discriminator, expert, 1.0, &ignored, expert_accuracy);
  class_loss(discriminator, generated, 0.0, &ignored, generated_accuracy);
}

DiscriminatorReport train_discriminator(TrainableMlp& discriminator, Adam& adam, const Eigen::MatrixXd& expert,
                                        const Eigen::MatrixXd& generated, int epochs, int minibatch,
                                        kernel::random::RandomStream& shuffle) {
  DiscriminatorSchedule schedule;
  schedule.epochs = epochs;
  schedule.minibatch = minibatch;
  return train_discriminator(discriminator, adam, expert, generated, schedule, shuffle);
}

DiscriminatorReport train_discriminator(TrainableMlp& discriminator, Adam& adam, const Eigen::MatrixXd& expert,
                                        const Eigen::MatrixXd& generated, const DiscriminatorSchedule& schedule,
                                        kernel::random::RandomStream& shuffle) {
  DiscriminatorReport report;
  const std::size_t n_g = static_cast<std::size_t>(generated.cols());
  const std::size_t n_e = static_cast<std::size_t>(expert.cols());
  if (n_g == 0 || n_e == 0) return report;
  const std::size_t size = static_cast<std::size_t>(std::max(schedule.minibatch, 1));
  const std::size_t per_cycle = (n_g + size - 1) / size;
  const std::uint64_t steps = schedule.steps > 0 ? static_cast<std::uint64_t>(schedule.steps)
                                                 : static_cast<std::uint64_t>(std::max(schedule.epochs, 0)) * per_cycle;
  const bool penalty = schedule.regularisers.gradient_penalty != 0.0;
  std::vector<std::size_t> g_order = identity_order(n_g), e_order = identity_order(n_e);
  shuffle_in_place(e_order, shuffle);
  std::size_t e_at = 0, g_at = n_g;
  DiscriminatorBatch batch;
  MlpCache cache;
  Eigen::VectorXd gradient(static_cast<Eigen::Index>(discriminator.parameter_count()));
  for (std::uint64_t step = 0; step < steps; ++step) {
    if (g_at == n_g) {  // a new cycle of the generated samples, in a new order
      shuffle_in_place(g_order, shuffle);
      g_at = 0;
    }
    const std::size_t m = std::min(size, n_g - g_at);
    batch.inputs.resize(generated.rows(), static_cast<Eigen::Index>(2 * m));
    batch.labels.assign(2 * m, 0.0);
    for (std::size_t k = 0; k < m; ++k) {
      batch.inputs.col(static_cast<Eigen::Index>(k)) = generated.col(static_cast<Eigen::Index>(g_order[g_at + k]));
      if (e_at == n_e) {  // the expert cycle starts again, in a new order
        shuffle_in_place(e_order, shuffle);
        e_at = 0;
      }
      batch.inputs.col(static_cast<Eigen::Index>(m + k)) = expert.col(static_cast<Eigen::Index>(e_order[e_at++]));
      batch.labels[m + k] = 1.0;
    }
    g_at += m;
    if (penalty) {
      batch.interpolates.resize(generated.rows(), static_cast<Eigen::Index>(m));
      for (std::size_t k = 0; k < m; ++k) {
        const double u = kernel::random::uniform01(shuffle);
        const auto e = batch.inputs.col(static_cast<Eigen::Index>(m + k));
        batch.interpolates.col(static_cast<Eigen::Index>(k)) =
            e + u * (batch.inputs.col(static_cast<Eigen::Index>(k)) - e);
      }
    }
    gradient.setZero();
    discriminator_loss(discriminator, batch, schedule.regularisers, &gradient, &cache);
    adam.step(discriminator.parameters(), gradient);
    ++report.steps;
  }
  double loss_e = 0.0, loss_g = 0.0;
  class_loss(discriminator, expert, 1.0, &loss_e, &report.expert_accuracy);
  class_loss(discriminator, generated, 0.0, &loss_g, &report.generated_accuracy);
  report.loss = 0.5 * (loss_e + loss_g);
  return report;
}

}  // namespace learner
