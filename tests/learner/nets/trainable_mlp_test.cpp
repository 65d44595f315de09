// The trainable MLP: backprop against central finite differences (relative 1e-6) for every activation, input
// gradients likewise, forward mode against reverse mode (u . J v = J^T u . v to 1e-10), forward mode against a
// finite difference along a direction, the forward pass against nn/'s float32 network of the same weights, and the
// round trip through float32 and an .imn model.
#include "learner/nets/trainable_mlp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "nn/model_file.hpp"

namespace {

using learner::TrainableMlp;

const nn::Activation kEvery[] = {nn::Activation::identity, nn::Activation::relu, nn::Activation::tanh,
                                 nn::Activation::sigmoid, nn::Activation::softplus};

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t stream) {
  kernel::random::RandomStream random(99, stream);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = kernel::random::standard_normal(random);
  }
  return m;
}

// A 5-7-6-3 network with `kind` on its hidden layers and biases away from zero.
TrainableMlp network(nn::Activation kind, std::uint64_t seed) {
  TrainableMlp mlp = learner::initial_trainable_mlp({5, 7, 6, 3}, kind, seed, 1);
  const Eigen::MatrixXd noise = random_matrix(static_cast<Eigen::Index>(mlp.parameter_count()), 1, seed + 7);
  for (std::size_t k = 0; k < mlp.layers().size(); ++k) {
    const std::size_t start =
        mlp.weight_offset(k) + static_cast<std::size_t>(mlp.layers()[k].outputs) * mlp.layers()[k].inputs;
    for (std::uint32_t o = 0; o < mlp.layers()[k].outputs; ++o) {
      mlp.parameters()[static_cast<Eigen::Index>(start + o)] = 0.3 * noise(static_cast<Eigen::Index>(start + o), 0);
    }
  }
  return mlp;
}

// A scalar loss of the outputs, sum over the batch of c . y with fixed weights c per output and sample.
double loss(const TrainableMlp& mlp, const Eigen::MatrixXd& x, const Eigen::MatrixXd& c) {
  learner::MlpCache cache;
  return mlp.forward(x, &cache).cwiseProduct(c).sum();
}

TEST(TrainableMlp, BackpropMatchesFiniteDifferencesForEveryActivation) {
  for (const nn::Activation kind : kEvery) {
    TrainableMlp mlp = network(kind, 3 + static_cast<int>(kind));
    const Eigen::MatrixXd x = random_matrix(5, 4, 1), c = random_matrix(3, 4, 2);
    learner::MlpCache cache;
    mlp.forward(x, &cache);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(mlp.parameter_count()));
    const Eigen::MatrixXd d_input = mlp.backward_to_input(cache, c, &gradient);
    double worst = 0.0;
    for (Eigen::Index p = 0; p < gradient.size(); ++p) {
      const double keep = mlp.parameters()[p], h = 1e-6 * std::fmax(1.0, std::fabs(keep));
      mlp.parameters()[p] = keep + h;
      const double up = loss(mlp, x, c);
      mlp.parameters()[p] = keep - h;
      const double down = loss(mlp, x, c);
      mlp.parameters()[p] = keep;
      const double numeric = (up - down) / (2.0 * h);
      worst = std::fmax(worst, std::fabs(gradient[p] - numeric) / std::fmax(1.0, std::fabs(numeric)));
    }
    EXPECT_LT(worst, 1e-6) << "activation " << static_cast<int>(kind);
    // The input gradient too.
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      for (Eigen::Index s = 0; s < x.cols(); ++s) {
        Eigen::MatrixXd xp = x, xm = x;
        xp(r, s) += 1e-6;
        xm(r, s) -= 1e-6;
        const double numeric = (loss(mlp, xp, c) - loss(mlp, xm, c)) / 2e-6;
        EXPECT_NEAR(d_input(r, s), numeric, 1e-6 * std::fmax(1.0, std::fabs(numeric)));
      }
    }
  }
}

TEST(TrainableMlp, ForwardModeAgreesWithReverseModeAndWithAFiniteDifference) {
  for (const nn::Activation kind : kEvery) {
    TrainableMlp mlp = network(kind, 11);
    const Eigen::MatrixXd x = random_matrix(5, 6, 3);
    const Eigen::VectorXd v = random_matrix(static_cast<Eigen::Index>(mlp.parameter_count()), 1, 4);
    const Eigen::MatrixXd u = random_matrix(3, 6, 5);
    learner::MlpCache cache;
    const Eigen::MatrixXd y = mlp.forward(x, &cache);
    const Eigen::MatrixXd jv = mlp.jvp(cache, v);
    Eigen::VectorXd jtu = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(mlp.parameter_count()));
    mlp.backward(cache, u, &jtu);
    const double left = u.cwiseProduct(jv).sum(), right = jtu.dot(v);
    EXPECT_NEAR(left, right, 1e-10 * std::fmax(1.0, std::fabs(left))) << "activation " << static_cast<int>(kind);
    // J v against (y(theta + h v) - y(theta - h v)) / 2h.
    const Eigen::VectorXd keep = mlp.parameters();
    const double h = 1e-6;
    mlp.parameters() = keep + h * v;
    learner::MlpCache up_cache;
    const Eigen::MatrixXd up = mlp.forward(x, &up_cache);
    mlp.parameters() = keep - h * v;
    learner::MlpCache down_cache;
    const Eigen::MatrixXd down = mlp.forward(x, &down_cache);
    mlp.parameters() = keep;
    const Eigen::MatrixXd numeric = (up - down) / (2.0 * h);
    EXPECT_LT((jv - numeric).cwiseAbs().maxCoeff(), 1e-6 * std::fmax(1.0, numeric.cwiseAbs().maxCoeff()));
    (void)y;
  }
}

TEST(TrainableMlp, MatchesNnFloat32AndRoundTripsThroughAnImnFile) {
  const TrainableMlp mlp = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  const learner::FloatMlp f = learner::to_float_mlp(mlp);
  std::vector<std::uint8_t> bytes(nn::model_file_bytes(f.mlp()));
  ASSERT_EQ(nn::write_model(f.mlp(), 20.0f, bytes.data(), bytes.size()), bytes.size());
  std::vector<std::uint32_t> storage(bytes.size() / 4 + 1);
  nn::Model model;
  nn::ModelError error;
  ASSERT_TRUE(nn::read_model(bytes.data(), bytes.size(), storage.data(), storage.size() * 4, &model, &error))
      << error.message;
  const TrainableMlp back = learner::from_float_mlp(model.mlp_f32());
  ASSERT_EQ(back.parameter_count(), mlp.parameter_count());
  EXPECT_LT((back.parameters() - mlp.parameters()).cwiseAbs().maxCoeff(), 1e-6) << "float32 rounding only";
  // The double forward pass against nn/'s float32 one on the same (rounded) weights.
  const Eigen::MatrixXd x = random_matrix(11, 50, 6);
  learner::MlpCache cache;
  const Eigen::MatrixXd y = back.forward(x, &cache);
  std::vector<float> in(11), out(2), scratch(nn::scratch_elements(f.mlp(), 1));
  for (Eigen::Index s = 0; s < x.cols(); ++s) {
    for (int i = 0; i < 11; ++i) in[static_cast<std::size_t>(i)] = static_cast<float>(x(i, s));
    nn::forward(model.mlp_f32(), in.data(), 1, out.data(), scratch.data());
    EXPECT_NEAR(out[0], y(0, s), 1e-5);
    EXPECT_NEAR(out[1], y(1, s), 1e-5);
  }
}

TEST(TrainableMlp, TheSameSeedGivesTheSameNetworkAndAnotherSeedAnother) {
  const TrainableMlp a = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  const TrainableMlp b = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  const TrainableMlp c = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 6, 1);
  EXPECT_EQ(a.parameter_count(), 11u * 32 + 32 + 32 * 32 + 32 + 32 * 2 + 2);
  EXPECT_TRUE(a.parameters() == b.parameters());
  EXPECT_FALSE(a.parameters() == c.parameters());
}

TEST(TrainableMlp, EigenBlockingIsFixed) {
  // Fixed before main, whatever the processor reports: products split their sums the same way everywhere.
  const learner::EigenBlocking b = learner::eigen_blocking();
  EXPECT_EQ(b.l1, 32 * 1024);
  EXPECT_EQ(b.l2, 256 * 1024);
  EXPECT_EQ(b.l3, 2 * 1024 * 1024);
}

}  // namespace
