// InDNet: the joint loss's gradient in every trained parameter against central differences, the discrimination
// gradient reaching the interpolator (and only when asked), the fixed block structure of the first layer, and a
// training round that lowers the interpolation error.
#include "learner/nets/indnet.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"
#include "learner/nets/float_mlp.hpp"

namespace {

constexpr int K = learner::kDrivingPointSize;

Eigen::MatrixXd uniform(Eigen::Index rows, Eigen::Index cols, kernel::random::RandomStream& r, double low = -0.9,
                        double high = 0.9) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index k = 0; k < rows; ++k) m(k, c) = low + (high - low) * kernel::random::uniform01(r);
  }
  return m;
}

// Interpolator inputs for random anchors and times (t_i - t_s and t_e - t_s in (0, 0.3]).
Eigen::MatrixXd inputs_of(Eigen::Index n, bool gap_input, kernel::random::RandomStream& r) {
  Eigen::MatrixXd x(learner::interpolator_input_size(gap_input), n);
  x.topRows(2 * K) = uniform(2 * K, n, r);
  x.bottomRows(x.rows() - 2 * K) = uniform(x.rows() - 2 * K, n, r, 0.01, 0.3);
  return x;
}

learner::InDNetBatch random_batch(bool gap_input, std::uint64_t seed) {
  kernel::random::RandomStream r(seed, 9);
  learner::InDNetBatch b;
  b.examples = inputs_of(7, gap_input, r);
  b.answers = uniform(K, 7, r);
  b.generated = uniform(K, 6, r);
  b.expert_gaps = inputs_of(5, gap_input, r);
  b.expert_points = uniform(K, 3, r);
  return b;
}

void check_gradients(double lambda, bool gap_input) {
  learner::InDNetOptions options;
  options.lambda = lambda;
  options.gap_input = gap_input;
  learner::InDNet net(options, 5);
  const learner::InDNetBatch batch = random_batch(gap_input, 11);
  Eigen::VectorXd g_int = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.interpolator().parameter_count()));
  Eigen::VectorXd g_disc = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.discriminator().parameter_count()));
  learner::indnet_loss(net, batch, options, &g_int, &g_disc);
  const auto loss = [&] { return learner::indnet_loss(net, batch, options, nullptr, nullptr).total; };
  const double worst_int = imin_test::worst_against_central_differences(net.interpolator().parameters(), g_int, loss,
                                                                        &net.interpolator_mask());
  const double worst_disc =
      imin_test::worst_against_central_differences(net.discriminator().parameters(), g_disc, loss);
  EXPECT_LT(worst_int, 1e-6) << "lambda " << lambda;
  EXPECT_LT(worst_disc, 1e-6) << "lambda " << lambda;
  // The fixed entries get exactly no gradient.
  for (Eigen::Index p = 0; p < g_int.size(); ++p) {
    if (net.interpolator_mask()[p] == 0.0) {
      EXPECT_EQ(g_int[p], 0.0) << p;
    }
  }
}

TEST(InDNet, TheJointLossGradientMatchesCentralDifferencesInEveryTrainedParameter) {
  check_gradients(0.5, false);
  check_gradients(0.5, true);
  check_gradients(0.0, false);  // L_D alone
  check_gradients(1.0, false);  // L_INT alone
}

TEST(InDNet, TheDiscriminationLossAloneTrainsTheInterpolatorUnlessItsGradientIsStopped) {
  learner::InDNetOptions options;
  options.lambda = 0.0;
  learner::InDNet net(options, 5);
  const learner::InDNetBatch batch = random_batch(false, 12);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.interpolator().parameter_count()));
  learner::indnet_loss(net, batch, options, &g, nullptr);
  EXPECT_GT(g.norm(), 1e-6);
  // Both embeddings and the last layer receive it.
  const std::size_t last = net.interpolator().weight_offset(net.interpolator().layers().size() - 1);
  EXPECT_GT(g.segment(static_cast<Eigen::Index>(last), 12).norm(), 0.0);
  EXPECT_GT(std::fabs(g[0]), 0.0);
  options.discrimination_into_interpolator = false;
  g.setZero();
  learner::indnet_loss(net, batch, options, &g, nullptr);
  EXPECT_EQ(g.norm(), 0.0);
}

TEST(InDNet, TheFirstLayerHoldsTwoSeparateEmbeddingsAndPassesTheTimeThrough) {
  learner::InDNetOptions options;
  options.gap_input = true;
  const learner::InDNet net(options, 3);
  EXPECT_EQ(learner::interpolator_structure_error(net.interpolator()), "");
  const learner::TrainableMlp& mlp = net.interpolator();
  ASSERT_EQ(mlp.layers()[0].outputs, 2 * 10 + 2u);
  // Changing the end point leaves h_s, changing the start point leaves h_e; the time units are the time inputs.
  kernel::random::RandomStream r(4, 4);
  Eigen::MatrixXd x = inputs_of(1, true, r);
  learner::MlpCache a, b;
  mlp.forward(x, &a);
  Eigen::MatrixXd moved = x;
  moved.block(K, 0, K, 1).array() += 0.3;
  mlp.forward(moved, &b);
  const Eigen::MatrixXd& h = a.inputs[1];
  const Eigen::MatrixXd& h_moved = b.inputs[1];
  EXPECT_EQ((h.topRows(10) - h_moved.topRows(10)).norm(), 0.0);
  EXPECT_GT((h.middleRows(10, 10) - h_moved.middleRows(10, 10)).norm(), 0.0);
  EXPECT_EQ(h(20, 0), x(2 * K, 0));
  EXPECT_EQ(h(21, 0), x(2 * K + 1, 0));
  // A network with a leak between the blocks is not an interpolator.
  learner::TrainableMlp broken = mlp;
  broken.parameters()[static_cast<Eigen::Index>(K)] = 0.1;  // h_s unit 0 sees p_e entry 0
  EXPECT_EQ(learner::interpolator_structure_error(broken),
            "has a first layer whose weight (0, 12) breaks the embeddings' block structure");
  learner::TrainableMlp biased = mlp;  // the first time unit's bias, right after layer 0's weights
  biased.parameters()[static_cast<Eigen::Index>(mlp.layers()[0].inputs * mlp.layers()[0].outputs + 20)] = 0.1;
  EXPECT_EQ(learner::interpolator_structure_error(biased),
            "has a first layer whose time unit 20 has a bias; it passes a time through");
}

TEST(InDNet, TrainingLowersTheInterpolationErrorAndKeepsTheStructure) {
  // Examples whose answer is the anchors' midpoint shifted by the time since the first, on points that vary in their
  // speed and action only (as driving points vary in a few entries; ten embedding units cannot carry twelve free
  // ones): learnable by the interpolator.
  kernel::random::RandomStream r(8, 8);
  learner::InterpolationSet examples;
  const Eigen::Index n = 400;
  examples.inputs = inputs_of(n, true, r);
  for (int k = 0; k < 2 * K; ++k) {
    if (k % K != 1 && k % K != K - 1) examples.inputs.row(k).setConstant(k % 3 == 0 ? 0.5 : -0.2);
  }
  examples.targets.resize(K, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    examples.targets.col(c) = 0.5 * (examples.inputs.block(0, c, K, 1) + examples.inputs.block(K, c, K, 1));
    examples.targets.col(c).array() += examples.inputs(2 * K, c) - 0.15;
    examples.places.push_back({});
  }
  learner::InDNetOptions options;
  options.gap_input = true;
  options.adam.learning_rate = 1e-3;
  options.epochs = 30;
  learner::InDNet net(options, 2);
  learner::Adam a_int(net.interpolator().parameter_count(), options.adam);
  learner::Adam a_disc(net.discriminator().parameter_count(), options.adam);
  kernel::random::RandomStream shuffle(2, 3);
  const Eigen::MatrixXd generated = examples.targets;
  const Eigen::MatrixXd expert_gaps = inputs_of(100, true, r);
  const Eigen::MatrixXd expert_points = uniform(K, 20, r);
  const learner::InDNetReport report =
      learner::train_indnet(net, a_int, a_disc, generated, examples, expert_gaps, expert_points, options, shuffle);
  std::printf("interpolation rmse %.4f -> %.4f over %llu steps\n", report.before.rmse, report.after.rmse,
              static_cast<unsigned long long>(report.steps));
  EXPECT_LT(report.after.rmse, 0.5 * report.before.rmse);
  EXPECT_EQ(report.steps, 30u * 13u);  // 400 generated points in minibatches of 32, 30 epochs
  EXPECT_EQ(learner::interpolator_structure_error(net.interpolator()), "");
  // The same seed and data give the same weights.
  learner::InDNet again(options, 2);
  learner::Adam b_int(again.interpolator().parameter_count(), options.adam);
  learner::Adam b_disc(again.discriminator().parameter_count(), options.adam);
  kernel::random::RandomStream shuffle_again(2, 3);
  learner::train_indnet(again, b_int, b_disc, generated, examples, expert_gaps, expert_points, options, shuffle_again);
  EXPECT_EQ(again.interpolator().parameters(), net.interpolator().parameters());
  EXPECT_EQ(again.discriminator().parameters(), net.discriminator().parameters());
}

TEST(InDNet, AnExpertClassOfObservedPointsAloneLeavesTheInterpolatorToL_Int) {
  // observed_share 1: every expert sample is an observed point, so with lambda 0 nothing reaches the interpolator;
  // a share of 0.5 trains it, and differently from the pooled default.
  kernel::random::RandomStream r(9, 9);
  learner::InterpolationSet examples;
  examples.inputs = inputs_of(64, false, r);
  examples.targets = uniform(K, 64, r);
  examples.places.resize(64);
  const Eigen::MatrixXd generated = uniform(K, 64, r), gaps = inputs_of(40, false, r), observed = uniform(K, 10, r);
  const auto trained = [&](double lambda, double share) {
    learner::InDNetOptions options;
    options.lambda = lambda;
    options.observed_share = share;
    options.epochs = 2;
    learner::InDNet net(options, 4);
    learner::Adam a(net.interpolator().parameter_count(), options.adam),
        b(net.discriminator().parameter_count(), options.adam);
    kernel::random::RandomStream shuffle(4, 4);
    learner::train_indnet(net, a, b, generated, examples, gaps, observed, options, shuffle);
    return net;
  };
  const learner::InDNet untrained(learner::InDNetOptions{}, 4);
  EXPECT_EQ(trained(0.0, 1.0).interpolator().parameters(), untrained.interpolator().parameters());
  EXPECT_NE(trained(0.0, 0.5).interpolator().parameters(), untrained.interpolator().parameters());
  EXPECT_NE(trained(0.5, 0.5).interpolator().parameters(), trained(0.5, -1.0).interpolator().parameters());
}

TEST(InDNet, TheInterpolatorRunsThroughNnAsAFloatNetwork) {
  learner::InDNetOptions options;
  const learner::InDNet net(options, 6);
  const learner::FloatMlp f = learner::to_float_mlp(net.interpolator());
  kernel::random::RandomStream r(6, 6);
  const Eigen::MatrixXd x = inputs_of(20, false, r);
  const Eigen::MatrixXd y = net.interpolate(x);
  std::vector<float> in(static_cast<std::size_t>(x.rows())), out(K);
  std::vector<float> scratch(nn::scratch_elements(f.mlp(), 1));
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (Eigen::Index k = 0; k < x.rows(); ++k) in[static_cast<std::size_t>(k)] = static_cast<float>(x(k, c));
    nn::forward(f.mlp(), in.data(), 1, out.data(), scratch.data());
    for (int k = 0; k < K; ++k) EXPECT_NEAR(out[static_cast<std::size_t>(k)], y(k, c), 1e-5);
  }
}

}  // namespace
