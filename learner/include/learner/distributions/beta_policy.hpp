// The Beta policy over a batch (DESIGN.md section 5): a TrainableMlp whose two outputs are the logits of
// alpha, beta = 1 + softplus. Mean log-probabilities, entropy and KL with their parameter gradients, and TRPO's
// exact Fisher-vector product F v = mean over samples of J^T I(alpha, beta) J v (forward mode J v, one backprop
// J^T u, I in trigamma form): no second backprop.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "learner/distributions/beta_distribution.hpp"
#include "learner/nets/trainable_mlp.hpp"

namespace learner {

// The mean over the samples of `observations` of term(s, p) (value and gradient in (alpha, beta) of sample s, whose
// Beta head is p), with its gradient in the policy's parameters added to `gradient` when not null: the one
// forward pass, logit chain rule and backprop that every per-sample Beta objective shares. `scratch`, when given,
// holds the forward pass.
template <class Term>
double mean_beta_objective(const TrainableMlp& policy, const Eigen::MatrixXd& observations, Eigen::VectorXd* gradient,
                           MlpCache* scratch, Term term) {
  MlpCache local;
  MlpCache& cache = scratch != nullptr ? *scratch : local;
  const Eigen::MatrixXd& z = policy.forward(observations, &cache);
  const auto n = static_cast<double>(z.cols());
  double total = 0.0;
  Eigen::MatrixXd d_z(2, gradient != nullptr ? z.cols() : 0);
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    const BetaParams p = beta_from_logits(z(0, s), z(1, s));
    BetaGradient g;
    total += term(static_cast<std::size_t>(s), p, gradient != nullptr ? &g : nullptr);
    if (gradient != nullptr) {
      const BetaGradient d = logit_gradient(z(0, s), z(1, s), g);
      d_z(0, s) = d.alpha / n;
      d_z(1, s) = d.beta / n;
    }
  }
  if (gradient != nullptr) policy.backward(cache, d_z, gradient);
  return total / n;
}

// The Beta parameters of every sample of a cached forward pass of a 2-output policy.
std::vector<BetaParams> beta_params_of(const MlpCache& cache);

// Mean over samples of KL(old[s] || policy(observations[:, s])), and its gradient in the policy's parameters
// (added to `gradient` when not null).
// (added to `gradient` when not null). `scratch`, when given, is the forward pass's cache (kept by a caller that
// evaluates many times).
double mean_beta_kl(const TrainableMlp& policy, const Eigen::MatrixXd& observations, const std::vector<BetaParams>& old,
                    Eigen::VectorXd* gradient, MlpCache* scratch = nullptr);

// Mean over samples of log pi(actions[s] | observations[:, s]) (x clamped as beta_log_prob does), with its
// gradient in the policy's parameters added to `gradient` when not null (behavioural cloning maximises it).
double mean_beta_log_prob(const TrainableMlp& policy, const Eigen::MatrixXd& observations,
                          const std::vector<double>& actions, Eigen::VectorXd* gradient, MlpCache* scratch = nullptr);

// Mean over samples of the policy's Beta entropy (nats), with its gradient added to `gradient` when not null.
double mean_beta_entropy(const TrainableMlp& policy, const Eigen::MatrixXd& observations, Eigen::VectorXd* gradient,
                         MlpCache* scratch = nullptr);

// Mean over samples of KL(old[s] || Beta of the logits z[:, s]) (2 x N logits of a forward pass).
double mean_beta_kl_of_outputs(const Eigen::MatrixXd& z, const std::vector<BetaParams>& old);

// F v + damping v, where F is the Fisher information of the policy's Beta distributions in its parameters,
// averaged over the samples of `cache` (a forward pass of `policy` at the parameters F is taken at).
Eigen::VectorXd fisher_vector_product(const TrainableMlp& policy, const MlpCache& cache, const Eigen::VectorXd& v,
                                      double damping);

// What F v needs of each sample that depends on the outputs of `cache` only (the logits' sigmoids and the Beta's
// Fisher information in (alpha, beta), divided by the sample count), so that the conjugate gradient's products
// compute them once per update: fisher_vector_product with them gives the same bits as without.
struct FisherWeights {
  Eigen::MatrixXd sigmoids;  // 2 x N
  Eigen::MatrixXd fisher;    // 3 x N: aa, ab, bb
};
FisherWeights fisher_weights(const MlpCache& cache);
Eigen::VectorXd fisher_vector_product(const TrainableMlp& policy, const MlpCache& cache, const FisherWeights& weights,
                                      const Eigen::VectorXd& v, double damping);

}  // namespace learner
