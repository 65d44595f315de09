#include "learner/distributions/beta_distribution.hpp"

#include "elementary/activations.hpp"
#include "elementary/exponential.hpp"

#include <cmath>

#include "learner/math/special_functions.hpp"

namespace learner {
namespace {

// log B(a, b) = log Gamma(a) + log Gamma(b) - log Gamma(a + b).
double log_beta_function(double a, double b) { return log_gamma(a) + log_gamma(b) - log_gamma(a + b); }

// softplus(z) = log(1 + e^z) without overflow, and its derivative sigmoid(z).
double softplus(double z) { return elementary::softplus(z); }
double sigmoid(double z) { return elementary::sigmoid(z); }

}  // namespace

BetaParams beta_from_logits(double z_alpha, double z_beta) { return {1.0 + softplus(z_alpha), 1.0 + softplus(z_beta)}; }

BetaGradient logit_gradient(double z_alpha, double z_beta, BetaGradient g) {
  return {g.alpha * sigmoid(z_alpha), g.beta * sigmoid(z_beta)};
}

double clamp_action(double x) {
  if (x < kBetaActionEpsilon) return kBetaActionEpsilon;
  if (x > 1.0 - kBetaActionEpsilon) return 1.0 - kBetaActionEpsilon;
  return x;  // NaN compares false both times and stays NaN
}

double beta_log_prob(BetaParams p, double x) {
  const double c = clamp_action(x);
  return (p.alpha - 1.0) * elementary::log(c) + (p.beta - 1.0) * elementary::log1p(-c) -
         log_beta_function(p.alpha, p.beta);
}

BetaGradient beta_log_prob_gradient(BetaParams p, double x) {
  const double c = clamp_action(x);
  const double both = digamma(p.alpha + p.beta);
  return {elementary::log(c) - digamma(p.alpha) + both, elementary::log1p(-c) - digamma(p.beta) + both};
}

double beta_entropy(BetaParams p) {
  const double a = p.alpha, b = p.beta;
  return log_beta_function(a, b) - (a - 1.0) * digamma(a) - (b - 1.0) * digamma(b) + (a + b - 2.0) * digamma(a + b);
}

BetaGradient beta_entropy_gradient(BetaParams p) {
  const double a = p.alpha, b = p.beta;
  const double both = (a + b - 2.0) * trigamma(a + b);
  return {-(a - 1.0) * trigamma(a) + both, -(b - 1.0) * trigamma(b) + both};
}

double beta_kl(BetaParams p, BetaParams q) {
  const double a1 = p.alpha, b1 = p.beta, a2 = q.alpha, b2 = q.beta;
  return log_beta_function(a2, b2) - log_beta_function(a1, b1) + (a1 - a2) * digamma(a1) + (b1 - b2) * digamma(b1) +
         (a2 - a1 + b2 - b1) * digamma(a1 + b1);
}

BetaGradient beta_kl_gradient_new(BetaParams p, BetaParams q) {
  const double old_both = digamma(p.alpha + p.beta), new_both = digamma(q.alpha + q.beta);
  return {digamma(q.alpha) - new_both - digamma(p.alpha) + old_both,
          digamma(q.beta) - new_both - digamma(p.beta) + old_both};
}

BetaFisher beta_fisher(BetaParams p) {
  const double both = trigamma(p.alpha + p.beta);
  return {trigamma(p.alpha) - both, -both, trigamma(p.beta) - both};
}

}  // namespace learner
