#include "learner/methods/behavioural_cloning.hpp"

#include <algorithm>

#include "learner/distributions/beta_distribution.hpp"
#include "learner/distributions/beta_policy.hpp"
#include "learner/optim/shuffle.hpp"

namespace learner {

double bc_loss(const TrainableMlp& policy, const Eigen::MatrixXd& observations, const std::vector<double>& actions,
               BcLoss loss, Eigen::VectorXd* gradient, MlpCache* scratch) {
  if (loss == BcLoss::beta_likelihood) {
    Eigen::VectorXd up;
    if (gradient != nullptr) up = Eigen::VectorXd::Zero(gradient->size());
    const double mean_log_prob =
        mean_beta_log_prob(policy, observations, actions, gradient != nullptr ? &up : nullptr, scratch);
    if (gradient != nullptr) *gradient -= up;
    return -mean_log_prob;
  }
  // The squared error of the Beta mean alpha / (alpha + beta); d mean / d alpha = beta / sum^2, d mean / d beta =
  // -alpha / sum^2.
  return mean_beta_objective(policy, observations, gradient, scratch,
                             [&](std::size_t s, const BetaParams& p, BetaGradient* g) {
                               const double sum = p.alpha + p.beta;
                               const double e = p.alpha / sum - actions[s];
                               if (g != nullptr) *g = {2.0 * e * p.beta / (sum * sum), -2.0 * e * p.alpha / (sum * sum)};
                               return e * e;
                             });
}

double train_bc(TrainableMlp& policy, Adam& adam, const Eigen::MatrixXd& observations,
                const std::vector<double>& actions, const BcOptions& options, kernel::random::RandomStream& shuffle) {
  const std::size_t n = static_cast<std::size_t>(observations.cols());
  if (n == 0) return 0.0;
  std::vector<std::size_t> order = identity_order(n);
  const std::size_t size = static_cast<std::size_t>(std::max(options.minibatch, 1));
  Eigen::MatrixXd x;
  std::vector<double> a;
  MlpCache cache;
  Eigen::VectorXd gradient(static_cast<Eigen::Index>(policy.parameter_count()));
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    shuffle_in_place(order, shuffle);
    for (std::size_t start = 0; start < n; start += size) {
      const std::size_t m = std::min(size, n - start);
      x.resize(observations.rows(), static_cast<Eigen::Index>(m));
      a.resize(m);
      for (std::size_t k = 0; k < m; ++k) {
        x.col(static_cast<Eigen::Index>(k)) = observations.col(static_cast<Eigen::Index>(order[start + k]));
        a[k] = actions[order[start + k]];
      }
      gradient.setZero();
      bc_loss(policy, x, a, options.loss, &gradient, &cache);
      adam.step(policy.parameters(), gradient);
    }
  }
  return bc_loss(policy, observations, actions, options.loss, nullptr);
}

namespace {

std::vector<std::uint32_t> bc_widths(Eigen::Index inputs, const std::vector<std::uint32_t>& hidden) {
  std::vector<std::uint32_t> w = {static_cast<std::uint32_t>(inputs)};
  w.insert(w.end(), hidden.begin(), hidden.end());
  w.push_back(2);
  return w;
}

}  // namespace

BcTrainer::BcTrainer(Eigen::MatrixXd observations, std::vector<double> actions, BcOptions options,
                     std::uint64_t seed, std::vector<std::uint32_t> hidden, AdamOptions adam)
    : observations_(std::move(observations)),
      actions_(std::move(actions)),
      options_(options),
      seed_(seed),
      policy_(initial_trainable_mlp(bc_widths(observations_.rows(), hidden), nn::Activation::tanh, seed, 1)),
      adam_(policy_.parameter_count(), adam),
      shuffle_(seed, 2) {
  options_.epochs = 1;
}

double BcTrainer::epoch() {
  const double loss = train_bc(policy_, adam_, observations_, actions_, options_, shuffle_);
  ++epochs_done_;
  return loss;
}

TrainingCheckpoint BcTrainer::checkpoint() const {
  TrainingCheckpoint c;
  c.method = "bc";
  c.iteration = epochs_done_;
  c.policy = policy_;
  c.adam_steps = adam_.steps();
  c.adam_first = adam_.first_moment();
  c.adam_second = adam_.second_moment();
  c.rollout_seeds = kernel::random::RandomStream(seed_, 0);
  c.shuffle = shuffle_;
  return c;
}

kernel::Expected<void> BcTrainer::restore(const TrainingCheckpoint& c) {
  if (c.method != "bc") return kernel::Error{"the checkpoint is from " + c.method + " training, not bc"};
  if (const std::string why = layer_mismatch(c.policy, policy_, "policy"); !why.empty()) return kernel::Error{why};
  if (!c.value.layers().empty() || !c.auxiliary.empty()) {
    return kernel::Error{"the checkpoint has a value or auxiliary network; a bc checkpoint has neither"};
  }
  if (c.shuffle.seed() != seed_) {
    return kernel::Error{"the checkpoint was made with seed " + std::to_string(c.shuffle.seed()) + "; expected " +
                         std::to_string(seed_)};
  }
  policy_ = c.policy;
  adam_.restore(c.adam_steps, c.adam_first, c.adam_second);
  shuffle_ = c.shuffle;
  epochs_done_ = c.iteration;
  return {};
}

}  // namespace learner
