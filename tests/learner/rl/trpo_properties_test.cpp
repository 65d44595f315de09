// TRPO's invariants as properties, so that none rests on the training golden hash alone: every accepted step keeps
// the mean KL (recomputed here, not read from the report) within the bound over many seeds, bounds and dampings;
// the first step of an update uses the full trust region (a full step lands near the bound, not at a fraction of
// it); a time-limited trajectory's last value target is r + gamma V(bootstrap) at TRPO's own call site, an exit's is
// r; and evaluation drives with the Beta mean (its tracks are those of a rollout driven by the mean).
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/random/samplers.hpp"
#include "kernel/sim/sim_fixtures.hpp"
#include "learner/distributions/beta_policy.hpp"
#include "learner/eval/evaluation.hpp"
#include "learner/nets/float_mlp.hpp"
#include "learner/rl/trpo.hpp"

namespace {

// A batch of `n` samples of random features and Beta actions in one time-limited trajectory per 10 samples, with
// rewards that favour larger actions in some states and smaller ones in others (a gradient to follow).
learner::RolloutBatch random_batch(std::uint64_t seed, std::size_t n) {
  kernel::random::RandomStream r(seed, 77);
  learner::RolloutBatch b;
  b.observations.resize(kernel::kFeatureCount, static_cast<Eigen::Index>(n));
  for (Eigen::Index c = 0; c < b.observations.cols(); ++c) {
    for (Eigen::Index i = 0; i < b.observations.rows(); ++i) b.observations(i, c) = kernel::random::uniform01(r);
    b.actions.push_back(0.05 + 0.9 * kernel::random::uniform01(r));
    const double sign = b.observations(1, c) > 0.5 ? 1.0 : -1.0;
    b.rewards.push_back(sign * (b.actions.back() - 0.5));
  }
  for (std::size_t first = 0; first < n; first += 10) {
    b.trajectories.push_back({0, static_cast<std::uint32_t>(first / 10), first, std::min<std::size_t>(10, n - first),
                              kernel::TrajectoryEnd::time_limit});
  }
  b.bootstrap_observations =
      Eigen::MatrixXd::Constant(kernel::kFeatureCount, static_cast<Eigen::Index>(b.trajectories.size()), 0.5);
  return b;
}

learner::TrainableMlp policy_of(std::uint64_t seed) {
  return learner::initial_trainable_mlp({static_cast<std::uint32_t>(kernel::kFeatureCount), 16, 16, 2},
                                        nn::Activation::tanh, seed, 1);
}

learner::TrainableMlp value_of(std::uint64_t seed) {
  return learner::initial_trainable_mlp({static_cast<std::uint32_t>(kernel::kFeatureCount), 16, 1},
                                        nn::Activation::tanh, seed, 2);
}

// The mean KL(old || new) over the batch, from the two policies' forward passes.
double mean_kl(const learner::TrainableMlp& old_policy, const learner::TrainableMlp& new_policy,
               const Eigen::MatrixXd& observations) {
  learner::MlpCache a, b;
  old_policy.forward(observations, &a);
  new_policy.forward(observations, &b);
  return learner::mean_beta_kl_of_outputs(b.output, learner::beta_params_of(a));
}

struct StepOutcome {
  learner::TrpoReport report;
  double measured_kl = 0.0;
  learner::TrainableMlp before, after;  // the policy
  learner::RolloutBatch batch;
};

StepOutcome one_update(std::uint64_t seed, double max_kl, double damping) {
  learner::TrainableMlp policy = policy_of(seed), value = value_of(seed);
  const learner::TrainableMlp before = policy;
  learner::Adam adam(value.parameter_count(), {});
  kernel::random::RandomStream shuffle(seed, 4);
  learner::TrpoOptions options;
  options.max_kl = max_kl;
  options.cg_damping = damping;
  const learner::RolloutBatch batch = random_batch(seed, 400);
  StepOutcome out;
  out.report = learner::trpo_update(policy, value, adam, batch, options, shuffle);
  out.measured_kl = mean_kl(before, policy, batch.observations);
  out.before = before;
  out.after = policy;
  out.batch = batch;
  return out;
}

TEST(TrpoProperties, EveryAcceptedStepKeepsTheMeanKlWithinTheBound) {
  int accepted = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (const double max_kl : {0.001, 0.01, 0.05}) {
      for (const double damping : {0.01, 0.1, 1.0}) {
        const StepOutcome o = one_update(seed, max_kl, damping);
        ++checked;
        if (!o.report.accepted) {
          EXPECT_EQ(o.measured_kl, 0.0) << "a refused step leaves the policy exactly as it was";
          continue;
        }
        ++accepted;
        EXPECT_LE(o.measured_kl, max_kl) << "seed " << seed << ", bound " << max_kl << ", damping " << damping;
        EXPECT_NEAR(o.measured_kl, o.report.kl, 1e-12 + 1e-9 * max_kl);
        EXPECT_GT(o.report.surrogate_gain, 0.0);
      }
    }
  }
  EXPECT_GT(accepted, checked / 2) << "the property must be exercised, not vacuous";
}

TEST(TrpoProperties, TheFirstStepOfAnUpdateUsesTheFullTrustRegion) {
  // The full step saturates the trust region of the quadratic model TRPO solves in: 0.5 s^T (F + damping I) s =
  // max_kl, with F the Fisher information at the old policy. A step accepted at the first trial of the line search is
  // that full step, so its curvature, measured here with the Fisher-vector product, lands on the bound; a step scaled
  // to a fraction of the region would land at the fraction's square. The true KL of such a step is near the undamped
  // part of the model, so the damping keeps it below the bound: with the paper's 0.1, at 0.2-0.5 of it here
  // (printed, not asserted; docs/LEARNER.md).
  int full_steps = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (const double max_kl : {0.001, 0.01, 0.05}) {
      for (const double damping : {0.01, 0.1}) {
        const StepOutcome o = one_update(seed, max_kl, damping);
        const learner::TrpoReport& r = o.report;
        if (!r.accepted || r.line_search_steps != 1) continue;
        ++full_steps;
        learner::MlpCache cache;
        o.before.forward(o.batch.observations, &cache);
        const Eigen::VectorXd step = o.after.parameters() - o.before.parameters();
        const double model_kl = 0.5 * step.dot(learner::fisher_vector_product(o.before, cache, step, damping));
        EXPECT_NEAR(model_kl / max_kl, 1.0, 1e-6) << "seed " << seed << ", bound " << max_kl << ", damping " << damping;
        const double undamped = 0.5 * step.dot(learner::fisher_vector_product(o.before, cache, step, 0.0));
        std::printf(
            "seed %llu, bound %g, damping %g: the full step's model KL %.6f of the bound (%.2f undamped), its "
            "true KL %.2f\n",
            static_cast<unsigned long long>(seed), max_kl, damping, model_kl / max_kl, undamped / max_kl,
            r.kl / max_kl);
      }
    }
  }
  EXPECT_GT(full_steps, 8);
}

TEST(TrpoProperties, ATimeLimitedTrajectorysLastValueTargetIsRewardPlusGammaTimesTheBootstrapValue) {
  learner::RolloutBatch b = random_batch(3, 20);  // two trajectories of 10
  b.trajectories[1].end = kernel::TrajectoryEnd::exit;
  b.bootstrap_observations.col(0).setConstant(0.9);
  b.bootstrap_observations.col(1).setZero();
  const learner::TrainableMlp value = value_of(3);
  learner::TrpoOptions options;
  std::vector<double> advantages, targets;
  learner::advantages_of(value, b, options, &advantages, &targets);
  learner::MlpCache cache;
  const double v_boot = value.forward(b.bootstrap_observations.col(0), &cache)(0, 0);
  EXPECT_DOUBLE_EQ(targets[9], b.rewards[9] + options.gamma * v_boot);
  EXPECT_DOUBLE_EQ(targets[19], b.rewards[19]) << "an exit is terminal";
  // And TRPO's own update reads those targets: its value loss before the fit is measured against them.
  learner::TrainableMlp policy = policy_of(3), fitted = value;
  learner::Adam adam(fitted.parameter_count(), {});
  kernel::random::RandomStream shuffle(3, 4);
  const learner::TrpoReport report = learner::trpo_update(policy, fitted, adam, b, options, shuffle);
  const Eigen::MatrixXd v = value.forward(b.observations, &cache);
  double loss = 0.0;
  for (std::size_t s = 0; s < b.samples(); ++s)
    loss += (v(0, static_cast<Eigen::Index>(s)) - targets[s]) * (v(0, static_cast<Eigen::Index>(s)) - targets[s]);
  EXPECT_DOUBLE_EQ(report.value_loss_before, loss / static_cast<double>(b.samples()));
}

TEST(TrpoProperties, EvaluationDrivesWithTheBetaMean) {
  const kernel::Model model = imin_test::model_of("ring", kernel::DriverKind::policy, 40);
  const learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  const nn::Model network = learner::float_model(policy, 20.0f);
  std::int64_t end_ms = 0;
  const std::vector<learner::VehicleTrack> evaluated = learner::policy_tracks(model, network, &end_ms);
  learner::RolloutWorker worker(model);
  const learner::RolloutBatch mean = worker.run({network, false, 0}, 0);
  const learner::RolloutBatch sampled = worker.run({network, true, 9}, 0);
  ASSERT_EQ(evaluated.size(), mean.trajectories.size());
  bool differs_from_sampled = false;
  for (std::size_t t = 0; t < mean.trajectories.size(); ++t) {
    const learner::Trajectory& trajectory = mean.trajectories[t];
    const learner::VehicleTrack& track = evaluated[t];
    ASSERT_EQ(track.vehicle, trajectory.ordinal);
    ASSERT_EQ(track.samples.size(), trajectory.count);
    for (std::size_t k = 0; k < trajectory.count; ++k) {
      EXPECT_EQ(track.samples[k].route_m, mean.route_m[trajectory.first + k]) << "vehicle " << t << ", point " << k;
      EXPECT_EQ(track.samples[k].speed_mps, mean.speeds_mps[trajectory.first + k]);
      differs_from_sampled = differs_from_sampled || track.samples[k].route_m != sampled.route_m[trajectory.first + k];
    }
  }
  EXPECT_TRUE(differs_from_sampled) << "the mean and a sample must drive differently, or the test proves nothing";
}

}  // namespace
