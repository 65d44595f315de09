// The Beta policy distribution: every gradient against a central finite difference (relative 1e-6), the Fisher
// information against a finite-difference Hessian of the KL (1e-5), and the invariants a density must keep: it
// integrates to 1 with the right mean and variance, KL(p || p) = 0 <= KL(p || q), entropy matches -E[log p], and
// clamped actions at the boundaries give finite log-densities.
#include "learner/distributions/beta_distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using learner::BetaParams;

const std::vector<BetaParams> kCases = {{1.0, 1.0}, {1.2, 3.5}, {2.0, 2.0}, {7.5, 1.05}, {30.0, 45.0}, {1.001, 120.0}};

// Central difference of f at x with a step relative to x.
template <class F>
double derivative(F&& f, double x) {
  const double h = 1e-5 * std::fmax(1.0, std::fabs(x));
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

void expect_relative(double analytic, double numeric, double tolerance, const char* what, BetaParams p) {
  EXPECT_LE(std::fabs(analytic - numeric), tolerance * std::fmax(1.0, std::fabs(numeric)))
      << what << " at alpha " << p.alpha << ", beta " << p.beta << ": analytic " << analytic << ", numeric " << numeric;
}

TEST(BetaDistribution, LogProbGradientMatchesFiniteDifferences) {
  for (const BetaParams p : kCases) {
    for (const double x : {1e-9, 0.01, 0.3, 0.5, 0.77, 0.999, 1.0}) {
      const learner::BetaGradient g = learner::beta_log_prob_gradient(p, x);
      expect_relative(g.alpha,
                      derivative(
                          [&](double a) {
                            return learner::beta_log_prob({a, p.beta}, x);
                          },
                          p.alpha),
                      1e-6, "d log p / d alpha", p);
      expect_relative(g.beta,
                      derivative(
                          [&](double b) {
                            return learner::beta_log_prob({p.alpha, b}, x);
                          },
                          p.beta),
                      1e-6, "d log p / d beta", p);
    }
  }
}

TEST(BetaDistribution, EntropyAndKlGradientsMatchFiniteDifferences) {
  for (const BetaParams p : kCases) {
    const learner::BetaGradient h = learner::beta_entropy_gradient(p);
    expect_relative(h.alpha,
                    derivative(
                        [&](double a) {
                          return learner::beta_entropy({a, p.beta});
                        },
                        p.alpha),
                    1e-6, "dH / d alpha", p);
    expect_relative(h.beta,
                    derivative(
                        [&](double b) {
                          return learner::beta_entropy({p.alpha, b});
                        },
                        p.beta),
                    1e-6, "dH / d beta", p);
    for (const BetaParams q : kCases) {
      const learner::BetaGradient k = learner::beta_kl_gradient_new(p, q);
      expect_relative(k.alpha,
                      derivative(
                          [&](double a) {
                            return learner::beta_kl(p, {a, q.beta});
                          },
                          q.alpha),
                      1e-6, "dKL / d alpha_new", q);
      expect_relative(k.beta,
                      derivative(
                          [&](double b) {
                            return learner::beta_kl(p, {q.alpha, b});
                          },
                          q.beta),
                      1e-6, "dKL / d beta_new", q);
    }
  }
}

TEST(BetaDistribution, LogitGradientsFollowTheSoftplusHead) {
  for (const double za : {-6.0, -0.7, 0.0, 1.3, 9.0}) {
    for (const double zb : {-3.0, 0.4, 5.5}) {
      const double x = 0.37;
      const BetaParams p = learner::beta_from_logits(za, zb);
      EXPECT_GT(p.alpha, 1.0);
      EXPECT_GT(p.beta, 1.0);
      const learner::BetaGradient g = learner::logit_gradient(za, zb, learner::beta_log_prob_gradient(p, x));
      expect_relative(
          g.alpha,
          derivative([&](double z) { return learner::beta_log_prob(learner::beta_from_logits(z, zb), x); }, za), 1e-6,
          "d log p / d z_alpha", p);
      expect_relative(
          g.beta, derivative([&](double z) { return learner::beta_log_prob(learner::beta_from_logits(za, z), x); }, zb),
          1e-6, "d log p / d z_beta", p);
    }
  }
}

TEST(BetaDistribution, FisherIsTheHessianOfTheKlAtTheOldPolicy) {
  for (const BetaParams p : kCases) {
    const learner::BetaFisher f = learner::beta_fisher(p);
    const auto kl = [&](double a, double b) { return learner::beta_kl(p, {a, b}); };
    // Second differences of the KL itself, Richardson-extrapolated from steps h and h/2 (error O(h^4)).
    const auto hessian = [&](double ha, double hb) {
      const double aa = (kl(p.alpha + ha, p.beta) - 2.0 * kl(p.alpha, p.beta) + kl(p.alpha - ha, p.beta)) / (ha * ha);
      const double bb = (kl(p.alpha, p.beta + hb) - 2.0 * kl(p.alpha, p.beta) + kl(p.alpha, p.beta - hb)) / (hb * hb);
      const double ab = (kl(p.alpha + ha, p.beta + hb) - kl(p.alpha + ha, p.beta - hb) - kl(p.alpha - ha, p.beta + hb) +
                         kl(p.alpha - ha, p.beta - hb)) /
                        (4.0 * ha * hb);
      return learner::BetaFisher{aa, ab, bb};
    };
    const double ha = 1e-3 * p.alpha, hb = 1e-3 * p.beta;
    const learner::BetaFisher coarse = hessian(ha, hb), fine = hessian(ha / 2.0, hb / 2.0);
    const double aa = (4.0 * fine.aa - coarse.aa) / 3.0;
    const double ab = (4.0 * fine.ab - coarse.ab) / 3.0;
    const double bb = (4.0 * fine.bb - coarse.bb) / 3.0;
    expect_relative(f.aa, aa, 1e-5, "I_aa", p);
    expect_relative(f.ab, ab, 1e-5, "I_ab", p);
    expect_relative(f.bb, bb, 1e-5, "I_bb", p);
    EXPECT_GT(f.aa, 0.0);
    EXPECT_GT(f.aa * f.bb - f.ab * f.ab, 0.0) << "positive definite";
  }
}

TEST(BetaDistribution, DensityIntegratesToOneWithItsMeanAndVariance) {
  for (const BetaParams p :
       {BetaParams{1.2, 3.5}, BetaParams{2.0, 2.0}, BetaParams{7.5, 3.0}, BetaParams{30.0, 45.0}}) {
    // Midpoint rule on a fine grid; the densities here are bounded, so 200,000 cells give 1e-7.
    constexpr int kCells = 200'000;
    double mass = 0.0, mean = 0.0, second = 0.0, neg_log = 0.0;
    for (int k = 0; k < kCells; ++k) {
      const double x = (k + 0.5) / kCells;
      const double density = std::exp(learner::beta_log_prob(p, x));
      mass += density / kCells;
      mean += x * density / kCells;
      second += x * x * density / kCells;
      neg_log -= learner::beta_log_prob(p, x) * density / kCells;
    }
    const double m = learner::beta_mean(p), s = p.alpha + p.beta;
    EXPECT_NEAR(mass, 1.0, 1e-6);
    EXPECT_NEAR(mean, m, 1e-6);
    EXPECT_NEAR(second - mean * mean, p.alpha * p.beta / (s * s * (s + 1.0)), 1e-6);
    EXPECT_NEAR(neg_log, learner::beta_entropy(p), 1e-5) << "entropy = -E[log p]";
  }
}

TEST(BetaDistribution, KlIsZeroOnlyAtItselfAndBoundaryActionsStayFinite) {
  for (const BetaParams p : kCases) {
    EXPECT_NEAR(learner::beta_kl(p, p), 0.0, 1e-12);
    for (const BetaParams q : kCases) {
      if (q.alpha != p.alpha || q.beta != p.beta) {
        EXPECT_GT(learner::beta_kl(p, q), 0.0);
      }
    }
    for (const double x : {0.0, 1.0, -0.5, 2.0}) {
      EXPECT_TRUE(std::isfinite(learner::beta_log_prob(p, x))) << x;
    }
  }
  EXPECT_EQ(learner::clamp_action(0.0), learner::kBetaActionEpsilon);
  EXPECT_EQ(learner::clamp_action(1.0), 1.0 - learner::kBetaActionEpsilon);
  EXPECT_TRUE(std::isnan(learner::clamp_action(std::nan(""))));
  // Beta(1, 1) is uniform: log p = 0 everywhere in (0, 1).
  EXPECT_NEAR(learner::beta_log_prob({1.0, 1.0}, 0.123), 0.0, 1e-12);
}

}  // namespace
