#include "learner/rl/trpo.hpp"

#include "elementary/exponential.hpp"

#include <cmath>

#include "hal/clock.hpp"
#include "learner/distributions/beta_policy.hpp"
#include "learner/optim/conjugate_gradient.hpp"
#include "learner/optim/shuffle.hpp"
#include "learner/rl/advantage.hpp"

namespace learner {
namespace {

double seconds_since(std::uint64_t start_ns) { return static_cast<double>(hal::monotonic_ns() - start_ns) * 1e-9; }

}  // namespace

void advantages_of(const TrainableMlp& value, const RolloutBatch& batch, const TrpoOptions& options,
                   std::vector<double>* advantages, std::vector<double>* value_targets, MlpCache* scratch) {
  MlpCache local;
  const Eigen::MatrixXd& values = value.forward(batch.observations, scratch != nullptr ? scratch : &local);
  MlpCache boot_cache;
  const Eigen::MatrixXd bootstrap = value.forward(batch.bootstrap_observations, &boot_cache);
  MlpCache last_cache;  // with bootstrapped exits: the value at each trajectory's last point
  Eigen::MatrixXd last_values;
  if (options.bootstrap_exits && !batch.trajectories.empty()) {
    Eigen::MatrixXd last(batch.observations.rows(), static_cast<Eigen::Index>(batch.trajectories.size()));
    for (std::size_t t = 0; t < batch.trajectories.size(); ++t) {
      const Trajectory& trajectory = batch.trajectories[t];
      last.col(static_cast<Eigen::Index>(t)) =
          batch.observations.col(static_cast<Eigen::Index>(trajectory.first + trajectory.count - 1));
    }
    last_values = value.forward(last, &last_cache);
  }
  advantages->assign(batch.samples(), 0.0);
  value_targets->assign(batch.samples(), 0.0);
  std::vector<double> rewards, v;
  for (std::size_t t = 0; t < batch.trajectories.size(); ++t) {
    const Trajectory& trajectory = batch.trajectories[t];
    rewards.assign(batch.rewards.begin() + static_cast<std::ptrdiff_t>(trajectory.first),
                   batch.rewards.begin() + static_cast<std::ptrdiff_t>(trajectory.first + trajectory.count));
    v.resize(trajectory.count);
    for (std::size_t k = 0; k < trajectory.count; ++k)
      v[k] = values(0, static_cast<Eigen::Index>(trajectory.first + k));
    const bool exit_bootstrapped = options.bootstrap_exits && trajectory.end == TrajectoryEnd::exit;
    const Advantages a = generalized_advantages(
        rewards, v, exit_bootstrapped ? TrajectoryEnd::time_limit : trajectory.end,
        exit_bootstrapped ? last_values(0, static_cast<Eigen::Index>(t)) : bootstrap(0, static_cast<Eigen::Index>(t)),
        options.gamma, options.lambda);
    for (std::size_t k = 0; k < trajectory.count; ++k) {
      (*advantages)[trajectory.first + k] = a.advantage[k];
      (*value_targets)[trajectory.first + k] = a.value_target[k];
    }
  }
  standardize(*advantages);
}

double trpo_surrogate(const TrainableMlp& policy, const Eigen::MatrixXd& observations,
                      const std::vector<double>& actions, const std::vector<double>& old_log_prob,
                      const std::vector<double>& advantages, Eigen::VectorXd* gradient, MlpCache* scratch) {
  MlpCache local;
  MlpCache& cache = scratch != nullptr ? *scratch : local;
  policy.forward(observations, &cache);
  return surrogate_of_forward(policy, cache, actions, old_log_prob, advantages, gradient);
}

double surrogate_of_forward(const TrainableMlp& policy, const MlpCache& cache, const std::vector<double>& actions,
                            const std::vector<double>& old_log_prob, const std::vector<double>& advantages,
                            Eigen::VectorXd* gradient) {
  const Eigen::MatrixXd& z = cache.output;
  const auto n = static_cast<double>(z.cols());
  double total = 0.0;
  Eigen::MatrixXd d_z(2, gradient != nullptr ? z.cols() : 0);
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    const auto k = static_cast<std::size_t>(s);
    const BetaParams p = beta_from_logits(z(0, s), z(1, s));
    const double ratio = elementary::exp(beta_log_prob(p, actions[k]) - old_log_prob[k]);
    total += ratio * advantages[k];
    if (gradient != nullptr) {
      const BetaGradient g = logit_gradient(z(0, s), z(1, s), beta_log_prob_gradient(p, actions[k]));
      const double scale = ratio * advantages[k] / n;
      d_z(0, s) = scale * g.alpha;
      d_z(1, s) = scale * g.beta;
    }
  }
  if (gradient != nullptr) policy.backward(cache, d_z, gradient);
  return total / n;
}

double value_loss(const TrainableMlp& value, const Eigen::MatrixXd& observations, const std::vector<double>& targets,
                  Eigen::VectorXd* gradient, MlpCache* scratch) {
  MlpCache local;
  MlpCache& cache = scratch != nullptr ? *scratch : local;
  const Eigen::MatrixXd& v = value.forward(observations, &cache);
  const auto n = static_cast<double>(v.cols());
  double total = 0.0;
  Eigen::MatrixXd d_v(1, v.cols());
  for (Eigen::Index s = 0; s < v.cols(); ++s) {
    const double e = v(0, s) - targets[static_cast<std::size_t>(s)];
    total += e * e;
    d_v(0, s) = 2.0 * e / n;
  }
  if (gradient != nullptr) value.backward(cache, d_v, gradient);
  return total / n;
}

TrpoReport trpo_update(TrainableMlp& policy, TrainableMlp& value, Adam& value_adam, const RolloutBatch& batch,
                       const TrpoOptions& options, kernel::random::RandomStream& shuffle, bool time_it,
                       TrpoWorkspace* workspace) {
  TrpoWorkspace local;
  TrpoWorkspace& w = workspace != nullptr ? *workspace : local;
  TrpoReport report;
  const std::size_t n = batch.samples();
  if (n == 0) return report;
  for (const double r : batch.rewards) report.mean_reward += r;
  report.mean_reward /= static_cast<double>(n);
  std::uint64_t clock = time_it ? hal::monotonic_ns() : 0;

  // The policy step.
  std::vector<double> advantages, targets;
  MlpCache& value_cache = w.value;
  advantages_of(value, batch, options, &advantages, &targets, &value_cache);
  for (std::size_t s = 0; s < n; ++s) {
    const double e = value_cache.output(0, static_cast<Eigen::Index>(s)) - targets[s];
    report.value_loss_before += e * e;
  }
  report.value_loss_before /= static_cast<double>(n);
  MlpCache& cache = w.policy;
  policy.forward(batch.observations, &cache);
  const std::vector<BetaParams> old = beta_params_of(cache);
  std::vector<double> old_log_prob(n);
  for (std::size_t s = 0; s < n; ++s) old_log_prob[s] = beta_log_prob(old[s], batch.actions[s]);
  std::vector<BetaParams> step_start = old;  // the policy where this step starts (its KL bound's reference)
  Eigen::VectorXd gradient(static_cast<Eigen::Index>(policy.parameter_count()));
  MlpCache& trial = w.trial;  // every pass of the line search reuses this memory
  bool last_accepted = false;
  double surrogate_first = 0.0;
  for (int step = 0; step < std::max(options.policy_steps, 1); ++step) {
    if (step > 0) {
      if (!last_accepted) break;  // the surrogate cannot rise from here: the next step would be the same search
      policy.forward(batch.observations, &cache);
      step_start = beta_params_of(cache);
    }
    gradient.setZero();
    const double surrogate_before =
        surrogate_of_forward(policy, cache, batch.actions, old_log_prob, advantages, &gradient);
    if (step == 0) surrogate_first = surrogate_before;
    // The samples' part of F depends on the outputs only: once per step, not per product (the same bits).
    const FisherWeights weights = fisher_weights(cache);
    const auto fisher = [&](const Eigen::VectorXd& v) {
      return fisher_vector_product(policy, cache, weights, v, options.cg_damping);
    };
    const ConjugateGradientResult solved = conjugate_gradient(fisher, gradient, options.cg_iterations);
    report.cg_residual = solved.residual_norm;
    // s^T F s = s^T (g - r) from CG's own residual: no eleventh product.
    const double half_curvature = 0.5 * (solved.x.dot(gradient) - solved.x.dot(solved.residual));
    if (time_it) {
      report.seconds_fvp_cg += seconds_since(clock);
      clock = hal::monotonic_ns();
    }
    const Eigen::VectorXd before = policy.parameters();
    last_accepted = false;
    if (half_curvature > 0.0 && std::isfinite(half_curvature)) {
      const Eigen::VectorXd full_step = solved.x * std::sqrt(options.max_kl / half_curvature);
      double fraction = 1.0;
      for (int k = 0; k <= options.line_search_halvings; ++k, fraction *= 0.5) {
        policy.parameters() = before + fraction * full_step;
        policy.forward(batch.observations, &trial);
        const double surrogate = surrogate_of_forward(policy, trial, batch.actions, old_log_prob, advantages, nullptr);
        const double kl = mean_beta_kl_of_outputs(trial.output, step_start);
        ++report.line_search_steps;
        if (surrogate - surrogate_before > options.min_surrogate_gain && kl <= options.max_kl &&
            std::isfinite(surrogate)) {
          last_accepted = true;
          report.accepted = true;
          ++report.policy_steps_accepted;
          report.surrogate_gain = surrogate - surrogate_first;
          report.kl = step == 0 ? kl : mean_beta_kl_of_outputs(trial.output, old);
          break;
        }
      }
    }
    if (!last_accepted) policy.parameters() = before;  // exactly the weights the step started from
    if (time_it) {
      report.seconds_line_search += seconds_since(clock);
      clock = hal::monotonic_ns();
    }
  }
  // The final weights' forward pass: the accepted trial, or (after a refused step, or none) the cache.
  for (const BetaParams& p : beta_params_of(last_accepted ? trial : cache)) report.entropy += beta_entropy(p);
  report.entropy /= static_cast<double>(n);

  // The value fit: Adam over shuffled minibatches.
  MlpCache& minibatch_cache = w.minibatch;
  std::vector<std::size_t> order = identity_order(n);
  const std::size_t size = static_cast<std::size_t>(std::max(options.value_minibatch, 1));
  Eigen::MatrixXd x;
  std::vector<double> t;
  Eigen::VectorXd value_gradient(static_cast<Eigen::Index>(value.parameter_count()));
  for (int epoch = 0; epoch < options.value_epochs; ++epoch) {
    shuffle_in_place(order, shuffle);
    for (std::size_t start = 0; start < n; start += size) {
      const std::size_t m = std::min(size, n - start);
      x.resize(batch.observations.rows(), static_cast<Eigen::Index>(m));
      t.resize(m);
      for (std::size_t k = 0; k < m; ++k) {
        x.col(static_cast<Eigen::Index>(k)) = batch.observations.col(static_cast<Eigen::Index>(order[start + k]));
        t[k] = targets[order[start + k]];
      }
      value_gradient.setZero();
      value_loss(value, x, t, &value_gradient, &minibatch_cache);
      value_adam.step(value.parameters(), value_gradient);
    }
  }
  report.value_loss = value_loss(value, batch.observations, targets, nullptr, &value_cache);
  if (time_it) report.seconds_value_fit = seconds_since(clock);
  return report;
}

}  // namespace learner
