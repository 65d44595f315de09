#include "learner/distributions/beta_policy.hpp"

#include "elementary/activations.hpp"

#include <cmath>

namespace learner {
namespace {

double sigmoid(double z) { return elementary::sigmoid(z); }

}  // namespace

std::vector<BetaParams> beta_params_of(const MlpCache& cache) {
  std::vector<BetaParams> params;
  params.reserve(static_cast<std::size_t>(cache.output.cols()));
  for (Eigen::Index s = 0; s < cache.output.cols(); ++s) {
    params.push_back(beta_from_logits(cache.output(0, s), cache.output(1, s)));
  }
  return params;
}

double mean_beta_kl(const TrainableMlp& policy, const Eigen::MatrixXd& observations, const std::vector<BetaParams>& old,
                    Eigen::VectorXd* gradient, MlpCache* scratch) {
  return mean_beta_objective(policy, observations, gradient, scratch,
                             [&](std::size_t s, const BetaParams& p, BetaGradient* g) {
                               if (g != nullptr) *g = beta_kl_gradient_new(old[s], p);
                               return beta_kl(old[s], p);
                             });
}

double mean_beta_log_prob(const TrainableMlp& policy, const Eigen::MatrixXd& observations,
                          const std::vector<double>& actions, Eigen::VectorXd* gradient, MlpCache* scratch) {
  return mean_beta_objective(policy, observations, gradient, scratch,
                             [&](std::size_t s, const BetaParams& p, BetaGradient* g) {
                               if (g != nullptr) *g = beta_log_prob_gradient(p, actions[s]);
                               return beta_log_prob(p, actions[s]);
                             });
}

double mean_beta_entropy(const TrainableMlp& policy, const Eigen::MatrixXd& observations, Eigen::VectorXd* gradient,
                         MlpCache* scratch) {
  return mean_beta_objective(policy, observations, gradient, scratch,
                             [](std::size_t, const BetaParams& p, BetaGradient* g) {
                               if (g != nullptr) *g = beta_entropy_gradient(p);
                               return beta_entropy(p);
                             });
}

double mean_beta_kl_of_outputs(const Eigen::MatrixXd& z, const std::vector<BetaParams>& old) {
  double total = 0.0;
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    total += beta_kl(old[static_cast<std::size_t>(s)], beta_from_logits(z(0, s), z(1, s)));
  }
  return total / static_cast<double>(z.cols());
}

FisherWeights fisher_weights(const MlpCache& cache) {
  const Eigen::MatrixXd& z = cache.output;
  FisherWeights w;
  w.sigmoids.resize(2, z.cols());
  w.fisher.resize(3, z.cols());
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    // Logits -> (alpha, beta) has the diagonal Jacobian sigmoid(z); I acts on (alpha, beta) tangents.
    w.sigmoids(0, s) = sigmoid(z(0, s));
    w.sigmoids(1, s) = sigmoid(z(1, s));
    const BetaFisher f = beta_fisher(beta_from_logits(z(0, s), z(1, s)));
    w.fisher(0, s) = f.aa;
    w.fisher(1, s) = f.ab;
    w.fisher(2, s) = f.bb;
  }
  return w;
}

Eigen::VectorXd fisher_vector_product(const TrainableMlp& policy, const MlpCache& cache, const FisherWeights& weights,
                                      const Eigen::VectorXd& v, double damping) {
  const Eigen::MatrixXd& jv = policy.jvp(cache, v);  // logit tangents, 2 x N
  const auto n = static_cast<double>(jv.cols());
  Eigen::MatrixXd u(2, jv.cols());
  for (Eigen::Index s = 0; s < jv.cols(); ++s) {
    const double sa = weights.sigmoids(0, s), sb = weights.sigmoids(1, s);
    const double da = sa * jv(0, s), db = sb * jv(1, s);
    const double aa = weights.fisher(0, s), ab = weights.fisher(1, s), bb = weights.fisher(2, s);
    u(0, s) = sa * (aa * da + ab * db) / n;
    u(1, s) = sb * (ab * da + bb * db) / n;
  }
  Eigen::VectorXd result = Eigen::VectorXd::Zero(v.size());
  policy.backward(cache, u, &result);
  result += damping * v;
  return result;
}

Eigen::VectorXd fisher_vector_product(const TrainableMlp& policy, const MlpCache& cache, const Eigen::VectorXd& v,
                                      double damping) {
  return fisher_vector_product(policy, cache, fisher_weights(cache), v, damping);
}

}  // namespace learner
