// The gradient penalty: the input gradient against central differences in the input, the penalty's parameter
// gradient (reverse mode through the backward pass) against central differences in every parameter for each hidden
// activation, and the penalty of a network whose slope is 1 everywhere is 0.
#include "learner/nets/gradient_penalty.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/random/samplers.hpp"
#include "learner/central_differences.hpp"

namespace {

Eigen::MatrixXd points(Eigen::Index rows, Eigen::Index cols, std::uint64_t stream) {
  kernel::random::RandomStream random(33, stream);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = 0.8 * kernel::random::standard_normal(random);
  }
  return m;
}

TEST(GradientPenalty, TheInputGradientMatchesCentralDifferencesInTheInput) {
  const learner::TrainableMlp net = learner::initial_trainable_mlp({5, 8, 6, 1}, nn::Activation::tanh, 2, 7);
  Eigen::MatrixXd x = points(5, 4, 1);
  const Eigen::MatrixXd g = learner::input_gradient(net, x);
  learner::MlpCache cache;
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      const double keep = x(r, c);
      x(r, c) = keep + 1e-6;
      const double up = net.forward(x, &cache)(0, c);
      x(r, c) = keep - 1e-6;
      const double down = net.forward(x, &cache)(0, c);
      x(r, c) = keep;
      EXPECT_NEAR(g(r, c), (up - down) / 2e-6, 1e-8) << "input " << r << " of sample " << c;
    }
  }
}

class GradientPenaltyByActivation : public ::testing::TestWithParam<nn::Activation> {};

TEST_P(GradientPenaltyByActivation, TheParameterGradientMatchesCentralDifferences) {
  learner::TrainableMlp net = learner::initial_trainable_mlp({6, 7, 5, 1}, GetParam(), 3, 9);
  // Non-zero biases, so that ReLU units sit on both sides of their kink and no activation is symmetric about 0.
  kernel::random::RandomStream random(4, 4);
  for (std::size_t k = 0; k < net.layers().size(); ++k) {
    const learner::LayerShape& l = net.layers()[k];
    for (std::uint32_t o = 0; o < l.outputs; ++o)
      net.parameters()[static_cast<Eigen::Index>(net.weight_offset(k) + l.outputs * l.inputs + o)] =
          0.3 * kernel::random::standard_normal(random);
  }
  const Eigen::MatrixXd x = points(6, 9, 2);
  const double weight = 2.5;
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.parameter_count()));
  const double penalty = learner::input_gradient_penalty(net, x, weight, &gradient);
  EXPECT_GT(penalty, 1e-3);
  EXPECT_EQ(penalty, learner::input_gradient_penalty(net, x, weight, nullptr));
  const double worst = imin_test::worst_against_central_differences(
      net.parameters(), gradient, [&] { return weight * learner::input_gradient_penalty(net, x, weight, nullptr); });
  EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Hidden, GradientPenaltyByActivation,
                         ::testing::Values(nn::Activation::tanh, nn::Activation::relu, nn::Activation::sigmoid,
                                           nn::Activation::softplus),
                         [](const ::testing::TestParamInfo<nn::Activation>& p) {
                           return std::string(nn::activation_name(p.param));
                         });

TEST(GradientPenalty, IsZeroWhereTheSlopeIsOneAndCountsAZeroGradientAsOne) {
  // f(x) = 0.6 x_0 + 0.8 x_1: |grad f| = 1 everywhere.
  learner::TrainableMlp unit(std::vector<learner::LayerShape>{{2, 1, nn::Activation::identity}});
  unit.parameters() << 0.6, 0.8, 0.3;
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(3);
  EXPECT_NEAR(learner::input_gradient_penalty(unit, points(2, 5, 3), 1.0, &gradient), 0.0, 1e-30);
  EXPECT_NEAR(gradient.norm(), 0.0, 1e-15);
  learner::TrainableMlp flat(std::vector<learner::LayerShape>{{2, 1, nn::Activation::identity}});
  flat.parameters() << 0.0, 0.0, 0.3;
  gradient.setZero();
  EXPECT_EQ(learner::input_gradient_penalty(flat, points(2, 5, 3), 1.0, &gradient), 1.0);
  EXPECT_EQ(gradient.norm(), 0.0);
}

}  // namespace
