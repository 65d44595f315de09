// The dense products on SIMD lanes against Eigen's own (the learner's build: EIGEN_DONT_VECTORIZE, fixed cache
// sizes), bit for bit, on every SIMD level this processor has: TrainableMlp's three products (W x, its += form,
// X dz^T accumulated into a gradient, W^T dz) on the paper's layer shapes and others, batches from a few samples to
// 5,000 (several column and depth blocks), with signed zeros among the weights and inputs.
#include "learner/nets/dense_products.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstring>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/nets/trainable_mlp.hpp"

namespace {

constexpr nn::SimdLevel kLevels[] = {nn::SimdLevel::scalar, nn::SimdLevel::sse2, nn::SimdLevel::avx2,
                                     nn::SimdLevel::avx512};

bool same_bits(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }

TEST(DenseProducts, TheNetworkProductsAreEigensOnEveryLevel) {
  (void)learner::eigen_blocking();  // the learner's fixed cache sizes
  kernel::random::RandomStream random(30, 1);
  auto normal = [&] { return kernel::random::standard_normal(random); };
  int compared = 0;
  for (const std::uint32_t outputs : {2u, 3u, 12u, 21u, 32u}) {
    for (const std::uint32_t inputs : {2u, 11u, 12u, 25u, 32u, 33u}) {
      for (const std::uint32_t batch : {2u, 5u, 19u, 37u, 128u, 1000u, 5000u}) {
        std::vector<double> w(outputs * inputs), wt(inputs * outputs), grad(outputs * inputs);
        for (double& v : w) v = normal();
        for (double& v : grad) v = normal();
        for (std::uint32_t o = 0; o < outputs; ++o)
          for (std::uint32_t i = 0; i < inputs; ++i) wt[i * outputs + o] = w[o * inputs + i];
        Eigen::MatrixXd x(inputs, batch), dz(outputs, batch), z0(outputs, batch);
        for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = normal();
        for (Eigen::Index k = 0; k < dz.size(); ++k) dz.data()[k] = normal();
        for (Eigen::Index k = 0; k < z0.size(); ++k) z0.data()[k] = normal();
        w[0] = -0.0;  // signed zeros: a product -0 must stay where Eigen keeps it
        wt[0] = -0.0;
        x(0, 1) = 0.0;
        const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> wmap(w.data(), inputs, outputs,
                                                                              Eigen::OuterStride<>(inputs));
        // Eigen's results.
        Eigen::MatrixXd z(outputs, batch), z_acc = z0, d_in(inputs, batch);
        z.noalias() = wmap.transpose() * x;
        z_acc.noalias() += wmap.transpose() * x;
        d_in.noalias() = wmap * dz;
        std::vector<double> d_w = grad;
        Eigen::Map<Eigen::MatrixXd>(d_w.data(), inputs, outputs).noalias() += x * dz.transpose();
        for (const nn::SimdLevel level : kLevels) {
          if (!nn::simd_level_available(level)) continue;
          const char* what = "";
          auto check = [&](bool applies, learner::GemmOperands g, const double* expected, std::size_t n) {
            if (!applies) return;
            learner::eigen_order_gemm(level, g);
            ASSERT_TRUE(same_bits(g.res, expected, n)) << what << ", level " << static_cast<int>(level) << ", "
                                                       << outputs << " x " << inputs << ", batch " << batch;
            ++compared;
          };
          Eigen::MatrixXd got(outputs, batch), got_acc = z0, got_in(inputs, batch);
          std::vector<double> got_w = grad;
          what = "W x";
          check(learner::gemm_applies(outputs, batch, inputs),
                {outputs, batch, inputs, wt.data(), outputs, x.data(), 1, inputs, got.data(), false}, z.data(),
                z.size());
          what = "+= W x";
          check(learner::gemm_applies(outputs, batch, inputs),
                {outputs, batch, inputs, wt.data(), outputs, x.data(), 1, inputs, got_acc.data(), true}, z_acc.data(),
                z_acc.size());
          what = "W^T dz";
          check(learner::gemm_applies(inputs, batch, outputs),
                {inputs, batch, outputs, w.data(), inputs, dz.data(), 1, outputs, got_in.data(), false}, d_in.data(),
                d_in.size());
          what = "+= X dz^T";
          check(learner::gemm_applies(inputs, outputs, batch),
                {inputs, outputs, batch, x.data(), inputs, dz.data(), outputs, 1, got_w.data(), true}, d_w.data(),
                d_w.size());
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

}  // namespace
