// Adam: the first steps against the published update written out by hand, convergence on a convex quadratic, and
// a restore from saved state continuing exactly as an uninterrupted run.
#include "learner/optim/adam.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Adam, FirstStepMovesEachParameterByTheLearningRateAgainstItsGradientSign) {
  learner::Adam adam(3, {0.01, 0.9, 0.999, 1e-8});
  Eigen::VectorXd x(3), g(3);
  x << 1.0, -2.0, 0.5;
  g << 4.0, -0.001, 0.0;
  adam.step(x, g);
  // m_hat = g, v_hat = g^2 after bias correction: the step is lr * g / (|g| + eps).
  EXPECT_NEAR(x[0], 1.0 - 0.01 * 4.0 / (4.0 + 1e-8), 1e-15);
  EXPECT_NEAR(x[1], -2.0 + 0.01 * 0.001 / (0.001 + 1e-8), 1e-15);
  EXPECT_EQ(x[2], 0.5);
  EXPECT_EQ(adam.steps(), 1u);
}

TEST(Adam, MinimisesAConvexQuadratic) {
  learner::Adam adam(2, {0.05, 0.9, 0.999, 1e-8});
  Eigen::VectorXd x(2);
  x << 3.0, -4.0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::VectorXd g = (Eigen::VectorXd(2) << 2.0 * (x[0] - 1.0), 20.0 * (x[1] + 0.5)).finished();
    adam.step(x, g);
  }
  EXPECT_NEAR(x[0], 1.0, 1e-3);
  EXPECT_NEAR(x[1], -0.5, 1e-3);
}

TEST(Adam, RestoredStateContinuesBitForBit) {
  const auto gradient = [](const Eigen::VectorXd& x) { return (2.0 * x.array() - 1.0).matrix().eval(); };
  learner::Adam whole(4, {});
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(4, -1.0, 2.0);
  Eigen::VectorXd y = x;
  for (int k = 0; k < 10; ++k) whole.step(x, gradient(x));
  learner::Adam first(4, {});
  for (int k = 0; k < 4; ++k) first.step(y, gradient(y));
  learner::Adam resumed(4, {});
  resumed.restore(first.steps(), first.first_moment(), first.second_moment());
  for (int k = 4; k < 10; ++k) resumed.step(y, gradient(y));
  EXPECT_TRUE(x == y);
}

}  // namespace
