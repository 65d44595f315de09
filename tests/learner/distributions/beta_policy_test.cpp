// The Beta policy over a batch: the mean KL's gradient against finite differences, the analytic Fisher-vector
// product against a finite-difference Hessian-vector product of the mean KL at the old policy (1e-5), and F
// symmetric positive semi-definite; conjugate gradient on F + damping against a direct solve.
#include "learner/distributions/beta_policy.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"
#include "learner/optim/conjugate_gradient.hpp"

namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t stream, double scale = 1.0) {
  kernel::random::RandomStream random(7, stream);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = scale * kernel::random::standard_normal(random);
  }
  return m;
}

struct PolicyBatch {
  learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 16, 16, 2}, nn::Activation::tanh, 3, 1);
  Eigen::MatrixXd observations = random_matrix(11, 40, 2);
  std::vector<learner::BetaParams> old;
  learner::MlpCache cache;
  PolicyBatch() {
    policy.forward(observations, &cache);
    old = learner::beta_params_of(cache);
  }
};

TEST(BetaPolicy, MeanKlGradientMatchesFiniteDifferences) {
  PolicyBatch s;
  // Away from the old policy, where the gradient is not zero.
  s.policy.parameters() += random_matrix(static_cast<Eigen::Index>(s.policy.parameter_count()), 1, 3, 0.05);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s.policy.parameter_count()));
  learner::mean_beta_kl(s.policy, s.observations, s.old, &gradient);
  EXPECT_LT(imin_test::worst_against_central_differences(
                s.policy.parameters(), gradient,
                [&] { return learner::mean_beta_kl(s.policy, s.observations, s.old, nullptr); }),
            1e-6);
}

TEST(BetaPolicy, MeanLogProbAndEntropyGradientsInTheWeightsMatchCentralDifferences) {
  PolicyBatch s;
  std::vector<double> actions;
  kernel::random::RandomStream random(7, 40);
  for (const learner::BetaParams& p : s.old) actions.push_back(kernel::random::beta_variate(random, p.alpha, p.beta));
  actions[0] = 0.0;  // clamped to 1e-6: still differentiable in the weights
  const Eigen::Index n = static_cast<Eigen::Index>(s.policy.parameter_count());
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
  learner::mean_beta_log_prob(s.policy, s.observations, actions, &gradient);
  EXPECT_LT(imin_test::worst_against_central_differences(
                s.policy.parameters(), gradient,
                [&] { return learner::mean_beta_log_prob(s.policy, s.observations, actions, nullptr); }),
            1e-6);
  gradient.setZero();
  learner::mean_beta_entropy(s.policy, s.observations, &gradient);
  EXPECT_LT(imin_test::worst_against_central_differences(
                s.policy.parameters(), gradient,
                [&] { return learner::mean_beta_entropy(s.policy, s.observations, nullptr); }),
            1e-6);
}

TEST(BetaPolicy, FisherVectorProductIsTheHessianOfTheMeanKl) {
  PolicyBatch s;
  const Eigen::Index n = static_cast<Eigen::Index>(s.policy.parameter_count());
  for (std::uint64_t trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd v = random_matrix(n, 1, 10 + trial);
    const Eigen::VectorXd fv = learner::fisher_vector_product(s.policy, s.cache, v, 0.0);
    // (grad KL(theta + h v) - grad KL(theta - h v)) / 2h at theta = theta_old.
    const Eigen::VectorXd keep = s.policy.parameters();
    const double h = 1e-5;
    Eigen::VectorXd up = Eigen::VectorXd::Zero(n), down = Eigen::VectorXd::Zero(n);
    s.policy.parameters() = keep + h * v;
    learner::mean_beta_kl(s.policy, s.observations, s.old, &up);
    s.policy.parameters() = keep - h * v;
    learner::mean_beta_kl(s.policy, s.observations, s.old, &down);
    s.policy.parameters() = keep;
    const Eigen::VectorXd hv = (up - down) / (2.0 * h);
    EXPECT_LT((fv - hv).norm(), 1e-5 * std::fmax(1.0, hv.norm())) << "trial " << trial;
    EXPECT_GE(v.dot(fv), 0.0) << "F is positive semi-definite";
  }
  // Symmetric: a . F b = b . F a.
  const Eigen::VectorXd a = random_matrix(n, 1, 20), b = random_matrix(n, 1, 21);
  EXPECT_NEAR(a.dot(learner::fisher_vector_product(s.policy, s.cache, b, 0.0)),
              b.dot(learner::fisher_vector_product(s.policy, s.cache, a, 0.0)), 1e-10);
}

TEST(BetaPolicy, ConjugateGradientOnTheDampedFisherMatchesADirectSolve) {
  // A small policy, so that F can be built column by column and solved directly.
  learner::TrainableMlp policy = learner::initial_trainable_mlp({3, 4, 2}, nn::Activation::tanh, 9, 1);
  const Eigen::MatrixXd observations = random_matrix(3, 25, 30);
  learner::MlpCache cache;
  policy.forward(observations, &cache);
  const Eigen::Index n = static_cast<Eigen::Index>(policy.parameter_count());
  const double damping = 0.1;
  Eigen::MatrixXd f(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    f.col(j) = learner::fisher_vector_product(policy, cache, Eigen::VectorXd::Unit(n, j), damping);
  }
  const Eigen::VectorXd g = random_matrix(n, 1, 31);
  const Eigen::VectorXd direct = f.ldlt().solve(g);
  const learner::ConjugateGradientResult cg = learner::conjugate_gradient(
      [&](const Eigen::VectorXd& v) { return learner::fisher_vector_product(policy, cache, v, damping); }, g,
      static_cast<int>(n) + 5, 1e-12);
  EXPECT_LT((cg.x - direct).norm(), 1e-8 * direct.norm())
      << cg.iterations << " iterations, residual " << cg.residual_norm;
  // With TRPO's 10 iterations the residual already falls well below |g|.
  const learner::ConjugateGradientResult ten = learner::conjugate_gradient(
      [&](const Eigen::VectorXd& v) { return learner::fisher_vector_product(policy, cache, v, damping); }, g, 10);
  EXPECT_EQ(ten.iterations, 10);
  EXPECT_LT(ten.residual_norm, 0.5 * g.norm());
  // The carried residual is b - A x, so TRPO's s^T F s = s^T (g - r) needs no further product.
  const double curvature = ten.x.dot(f * ten.x);
  EXPECT_NEAR(ten.x.dot(g) - ten.x.dot(ten.residual), curvature, 1e-10 * curvature);
  EXPECT_NEAR((g - f * ten.x - ten.residual).norm(), 0.0, 1e-10 * g.norm());
}

}  // namespace
