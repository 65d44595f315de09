#include "learner/methods/behavioural_cloning.hpp"

#include <algorithm>

#include "kernel/canonical_hash.hpp"
#include "learner/distributions/beta_distribution.hpp"
#include "learner/distributions/beta_policy.hpp"
#include "learner/optim/shuffle.hpp"
#include "learner/streams.hpp"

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
                               if (g != nullptr)
                                 *g = {2.0 * e * p.beta / (sum * sum), -2.0 * e * p.alpha / (sum * sum)};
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

BcTrainer::BcTrainer(Eigen::MatrixXd observations, std::vector<double> actions, BcOptions options, std::uint64_t seed,
                     std::vector<std::uint32_t> hidden, AdamOptions adam)
    : observations_(std::move(observations)),
      actions_(std::move(actions)),
      options_(options),
      seed_(seed),
      policy_(initial_trainable_mlp(bc_widths(observations_.rows(), hidden), nn::Activation::tanh, seed,
                                    streams::kBcPolicyInit)),
      adam_(policy_.parameter_count(), adam),
      shuffle_(seed, streams::kBcShuffle),
      planned_(static_cast<std::uint64_t>(std::max(options.epochs, 0))) {
  options_.epochs = 1;
}

double BcTrainer::epoch() {
  const double loss = train_bc(policy_, adam_, observations_, actions_, options_, shuffle_);
  ++epochs_done_;
  return loss;
}

IterationReport BcTrainer::iterate() {
  const double loss = epoch();
  return {epochs_done_, {{"loss", loss, 5}}};
}

Checkpoint BcTrainer::checkpoint() const {
  Checkpoint c;
  c.method = "bc";
  c.seed = seed_;
  c.iteration = epochs_done_;
  c.put_trained("policy", policy_, adam_);
  c.put_stream("shuffle", shuffle_);
  return c;
}

kernel::Expected<void> BcTrainer::restore(const Checkpoint& c) {
  const PartRestore parts = PartRestore(c).trained("policy", policy_, adam_).stream("shuffle", shuffle_);
  if (kernel::Expected<void> fits = parts.check(); !fits.ok()) return fits;
  if (c.find("shuffle")->stream.seed() != seed_) {
    return kernel::Error{"the checkpoint was made with seed " + std::to_string(c.find("shuffle")->stream.seed()) +
                         "; expected " + std::to_string(seed_)};
  }
  parts.assign();
  epochs_done_ = c.iteration;
  return {};
}

TrainedResult BcTrainer::result() const {
  TrainedResult r;
  r.networks.push_back({"policy", policy_, speed_scale_mps_});
  return r;
}

std::uint64_t BcTrainer::weight_hash() const {
  kernel::CanonicalHasher hasher;
  for (const Eigen::VectorXd* v : {&policy_.parameters(), &adam_.first_moment(), &adam_.second_moment()}) {
    hasher.add_u64(static_cast<std::uint64_t>(v->size()));
    for (Eigen::Index k = 0; k < v->size(); ++k) hasher.add_f64((*v)[k]);
  }
  hasher.add_u64(adam_.steps());
  return hasher.digest();
}

// The row's factory (method_kinds.cpp): BC on the expert's points for the budget's epochs.
kernel::Expected<std::unique_ptr<Method>> make_bc(const MethodSetup& setup) {
  BcOptions options;
  options.epochs = setup.iterations;
  auto method = std::make_unique<BcTrainer>(setup.expert.observations(), setup.expert.actions(setup.speed_scale_mps),
                                            options, setup.seed, std::vector<std::uint32_t>{32, 32},
                                            AdamOptions{setup.settings.number("bc-lr")});
  method->set_speed_scale(setup.speed_scale_mps);
  return std::unique_ptr<Method>(std::move(method));
}

}  // namespace learner
