// The Beta policy head's distribution in double precision, for training (DESIGN.md section 5): parameters from the
// network's two outputs (alpha, beta = 1 + softplus), the log-density of an action x in (0, 1) clamped to
// [1e-6, 1 - 1e-6], entropy, KL divergence, their gradients, and the Fisher information in trigamma form.
// Pure functions of their arguments, thread-safe (learner/special_functions.hpp).
#pragma once

namespace learner {

// The parameters of a Beta distribution, both > 0 (> 1 when made from logits).
struct BetaParams {
  double alpha = 1.0;
  double beta = 1.0;
};

// A pair of partial derivatives with respect to (alpha, beta), or to the two logits.
struct BetaGradient {
  double alpha = 0.0;
  double beta = 0.0;
};

// The Fisher information of Beta(alpha, beta) with respect to (alpha, beta), a symmetric positive definite 2 x 2
// matrix [[aa, ab], [ab, bb]]: the Hessian of KL(p || q) in q at q = p.
struct BetaFisher {
  double aa = 0.0;
  double ab = 0.0;
  double bb = 0.0;
};

// The clamp applied to every action before a log-density: [kBetaActionEpsilon, 1 - kBetaActionEpsilon].
inline constexpr double kBetaActionEpsilon = 1e-6;

// alpha = 1 + softplus(z_alpha), beta = 1 + softplus(z_beta): the policy head's parameters from its logits.
BetaParams beta_from_logits(double z_alpha, double z_beta);

// d alpha / d z_alpha (= sigmoid(z_alpha)) and likewise for beta: multiplies a parameter gradient into a logit
// gradient.
BetaGradient logit_gradient(double z_alpha, double z_beta, BetaGradient with_respect_to_params);

// x clamped to [kBetaActionEpsilon, 1 - kBetaActionEpsilon]; NaN stays NaN.
double clamp_action(double x);

// log p(x) = (alpha - 1) log x + (beta - 1) log(1 - x) - log B(alpha, beta), x clamped first.
double beta_log_prob(BetaParams p, double x);

// The gradient of beta_log_prob in (alpha, beta), at the clamped x.
BetaGradient beta_log_prob_gradient(BetaParams p, double x);

// The differential entropy in nats.
double beta_entropy(BetaParams p);

// The gradient of beta_entropy in (alpha, beta).
BetaGradient beta_entropy_gradient(BetaParams p);

// KL(p || q) in nats, >= 0, zero when q = p.
double beta_kl(BetaParams p, BetaParams q);

// The gradient of beta_kl(p, q) in q's (alpha, beta), p held fixed (TRPO: p the old policy, q the new one).
BetaGradient beta_kl_gradient_new(BetaParams p, BetaParams q);

// The Fisher information at p.
BetaFisher beta_fisher(BetaParams p);

// The mean alpha / (alpha + beta).
inline double beta_mean(BetaParams p) { return p.alpha / (p.alpha + p.beta); }

}  // namespace learner
