// The dense products on SIMD lanes against Eigen's own (the learner's build: EIGEN_DONT_VECTORIZE, fixed cache
// sizes), bit for bit, on every SIMD level this processor has: the paper's layer shapes and others, batches from a
// few samples to 40,000 (several column and depth blocks), with signed zeros among the weights and inputs.
#include "learner/nets/dense_products.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstring>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/nets/trainable_mlp.hpp"

namespace {

TEST(DenseProducts, TheForwardProductIsEigensOnEveryLevel) {
  (void)learner::eigen_blocking();  // the learner's fixed cache sizes
  kernel::random::RandomStream random(30, 1);
  int compared = 0;
  for (const std::uint32_t outputs : {2u, 3u, 12u, 21u, 32u}) {
    for (const std::uint32_t inputs : {1u, 2u, 11u, 12u, 25u, 32u, 33u}) {
      for (const std::uint32_t batch : {2u, 5u, 19u, 37u, 128u, 1000u, 5000u, 6600u, 40000u}) {
        if (!learner::dense_product_applies(outputs, inputs, batch)) continue;
        std::vector<double> w(outputs * inputs);
        for (double& v : w) v = kernel::random::standard_normal(random);
        Eigen::MatrixXd x(inputs, batch);
        for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = kernel::random::standard_normal(random);
        w[0] = -0.0;  // signed zeros: a product -0 must stay where Eigen keeps it
        x(0, 1) = 0.0;
        const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> wt(w.data(), inputs, outputs,
                                                                             Eigen::OuterStride<>(inputs));
        Eigen::MatrixXd expected(outputs, batch);
        expected.noalias() = wt.transpose() * x;
        for (const nn::SimdLevel level :
             {nn::SimdLevel::scalar, nn::SimdLevel::sse2, nn::SimdLevel::avx2, nn::SimdLevel::avx512}) {
          if (!nn::simd_level_available(level)) continue;
          Eigen::MatrixXd got(outputs, batch);
          std::vector<double> scratch(inputs * outputs);
          learner::dense_forward_product(level, w.data(), outputs, inputs, x.data(), batch, got.data(),
                                         scratch.data());
          ASSERT_EQ(std::memcmp(got.data(), expected.data(), sizeof(double) * got.size()), 0)
              << "level " << static_cast<int>(level) << ", " << outputs << " x " << inputs << ", batch " << batch;
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 200);
}

}  // namespace
