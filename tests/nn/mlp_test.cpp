// MLPs: float32 forward against a naive double evaluation (1e-6 relative), fixed-point forward against an
// independent int64 reference of the documented arithmetic (bit for bit), batches against single rows, and the
// accumulator bound; none of it allocates.
#include "nn/mlp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "nn/beta_head.hpp"
#include "nn/model_file.hpp"
#include "support/allocation_counter.hpp"

namespace {

// A small deterministic generator for test weights (not the project RNG: these are fixtures).
struct Lcg {
  std::uint64_t state;
  double uniform() {  // [-1, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  }
};

struct FloatNet {
  std::vector<std::vector<float>> weights, biases;
  std::vector<nn::DenseF32> layers;
  nn::MlpF32 mlp() const { return {layers.data(), static_cast<std::uint32_t>(layers.size())}; }
};

// 11-32-32-2 with tanh, relu and identity: the paper's policy shape.
FloatNet policy_net(std::uint64_t seed) {
  FloatNet net;
  const std::uint32_t sizes[] = {11, 32, 32, 2};
  const nn::Activation acts[] = {nn::Activation::tanh, nn::Activation::relu, nn::Activation::identity};
  Lcg lcg{seed};
  for (int k = 0; k < 3; ++k) {
    std::vector<float> w(sizes[k] * sizes[k + 1]), b(sizes[k + 1]);
    for (float& v : w) v = static_cast<float>(lcg.uniform() / std::sqrt(sizes[k]));
    for (float& v : b) v = static_cast<float>(0.1 * lcg.uniform());
    net.weights.push_back(std::move(w));
    net.biases.push_back(std::move(b));
  }
  for (int k = 0; k < 3; ++k) {
    net.layers.push_back({sizes[k], sizes[k + 1], net.weights[k].data(), net.biases[k].data(), acts[k]});
  }
  return net;
}

double act_double(nn::Activation kind, double x) {
  switch (kind) {
    case nn::Activation::identity:
      return x;
    case nn::Activation::relu:
      return x > 0 ? x : 0;
    case nn::Activation::tanh:
      return std::tanh(x);
    case nn::Activation::sigmoid:
      return 1 / (1 + std::exp(-x));
    case nn::Activation::softplus:
      return std::log1p(std::exp(-std::fabs(x))) + std::fmax(x, 0.0);
  }
  return x;
}

// The naive double evaluation of `net`; `magnitude` receives, per output, |b| + sum |w h| of the last layer (the
// size of the terms whose sum the output is).
std::vector<double> naive_double(const FloatNet& net, const std::vector<double>& input,
                                 std::vector<double>* magnitude) {
  std::vector<double> x = input;
  for (const nn::DenseF32& layer : net.layers) {
    std::vector<double> y(layer.outputs);
    magnitude->assign(layer.outputs, 0.0);
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      double sum = layer.bias[o];
      (*magnitude)[o] = std::fabs(layer.bias[o]);
      for (std::uint32_t i = 0; i < layer.inputs; ++i) {
        const double term = static_cast<double>(layer.weights[o * layer.inputs + i]) * x[i];
        sum += term;
        (*magnitude)[o] += std::fabs(term);
      }
      y[o] = act_double(layer.activation, sum);
    }
    x = y;
  }
  return x;
}

TEST(MlpF32, MatchesANaiveDoubleEvaluation) {
  const FloatNet net = policy_net(1);
  const nn::MlpF32 mlp = net.mlp();
  std::vector<float> scratch(nn::scratch_elements(mlp, 1));
  Lcg lcg{7};
  double worst = 0.0;
  double worst_plain = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<float> in(11);
    std::vector<double> in_d(11);
    for (int i = 0; i < 11; ++i) in_d[i] = in[i] = static_cast<float>(2.0 * lcg.uniform());
    float out[2];
    nn::forward(mlp, in.data(), 1, out, scratch.data());
    std::vector<double> magnitude;
    const std::vector<double> expected = naive_double(net, in_d, &magnitude);
    for (int o = 0; o < 2; ++o) {
      // Relative to the terms summed: float32 rounding is relative to them, so an output that cancels to near
      // zero has a large error relative to itself (the plain relative error is printed for the record).
      const double error = std::fabs(out[o] - expected[o]);
      worst = std::max(worst, error / std::fmax(std::fabs(expected[o]), magnitude[o]));
      worst_plain = std::max(worst_plain, error / std::fabs(expected[o]));
    }
  }
  std::printf("float32 vs double: worst error %.2e relative to the terms summed, %.2e relative to the output\n", worst,
              worst_plain);
  EXPECT_LT(worst, 1e-6);
}

TEST(MlpF32, ABatchEqualsItsRowsOneByOne) {
  const FloatNet net = policy_net(2);
  const nn::MlpF32 mlp = net.mlp();
  constexpr std::uint32_t kBatch = 37;
  std::vector<float> in(11 * kBatch), out(2 * kBatch), scratch(nn::scratch_elements(mlp, kBatch));
  Lcg lcg{3};
  for (float& v : in) v = static_cast<float>(lcg.uniform());
  nn::forward(mlp, in.data(), kBatch, out.data(), scratch.data());
  std::vector<float> one(2), scratch1(nn::scratch_elements(mlp, 1));
  for (std::uint32_t r = 0; r < kBatch; ++r) {
    nn::forward(mlp, in.data() + 11 * r, 1, one.data(), scratch1.data());
    EXPECT_EQ(one[0], out[2 * r]);
    EXPECT_EQ(one[1], out[2 * r + 1]);
  }
  EXPECT_EQ(nn::scratch_bytes(mlp, kBatch), 2u * 32 * kBatch * sizeof(float));
  EXPECT_EQ(nn::scratch_elements(mlp, 1), 2u * 32 * 16);  // at least two 16-row blocks of the widest layer
}

// A network of the given widths with one activation per layer and weights, biases and inputs from `seed`; a few
// weights are -0 and a few biases are -0 and large, so signed zeros and saturated tanh reach every path.
FloatNet shaped_net(const std::vector<std::uint32_t>& widths, const std::vector<nn::Activation>& acts,
                    std::uint64_t seed) {
  FloatNet net;
  Lcg lcg{seed};
  for (std::size_t k = 0; k + 1 < widths.size(); ++k) {
    std::vector<float> w(widths[k] * widths[k + 1]), b(widths[k + 1]);
    for (float& v : w) v = static_cast<float>(2.0 * lcg.uniform() / std::sqrt(widths[k]));
    for (float& v : b) v = static_cast<float>(0.5 * lcg.uniform());
    w[0] = -0.0f;
    b[0] = -0.0f;
    if (b.size() > 1) b[1] = 30.0f;
    net.weights.push_back(std::move(w));
    net.biases.push_back(std::move(b));
  }
  for (std::size_t k = 0; k + 1 < widths.size(); ++k) {
    net.layers.push_back({widths[k], widths[k + 1], net.weights[k].data(), net.biases[k].data(), acts[k]});
  }
  return net;
}

const nn::SimdLevel kLevels[] = {nn::SimdLevel::scalar, nn::SimdLevel::sse2, nn::SimdLevel::avx2,
                                 nn::SimdLevel::avx512};

// Every SIMD level, with and without weights by input, gives forward_reference's bits: on the policy shape and on
// shapes whose widths leave tails at every block size, with every activation, at batches from 1 to 40 and 1,000.
TEST(MlpF32, EverySimdLevelGivesTheReferenceBits) {
  struct Shape {
    std::vector<std::uint32_t> widths;
    std::vector<nn::Activation> acts;
  };
  using A = nn::Activation;
  const Shape shapes[] = {
      {{11, 32, 32, 2}, {A::tanh, A::tanh, A::identity}},
      {{11, 32, 32, 2}, {A::tanh, A::relu, A::identity}},
      {{7, 19, 33, 5}, {A::relu, A::tanh, A::sigmoid}},
      {{3, 17, 1}, {A::softplus, A::tanh}},
      {{40, 1, 9}, {A::tanh, A::identity}},
  };
  int compared = 0;
  for (std::size_t s = 0; s < std::size(shapes); ++s) {
    const FloatNet net = shaped_net(shapes[s].widths, shapes[s].acts, 100 + s);
    const nn::MlpF32 plain = net.mlp();
    std::vector<float> by_input(nn::weights_by_input_elements(plain));
    std::vector<nn::DenseF32> by_input_layers(plain.layer_count);
    const nn::MlpF32 prepared = nn::with_weights_by_input(plain, by_input.data(), by_input_layers.data());
    const std::uint32_t n_in = shapes[s].widths.front(), n_out = shapes[s].widths.back();
    std::vector<std::uint32_t> batches;
    for (std::uint32_t b = 1; b <= 40; ++b) batches.push_back(b);
    batches.push_back(1000);
    for (const std::uint32_t batch : batches) {
      std::vector<float> in(n_in * batch);
      Lcg lcg{batch * 31u + s};
      for (float& v : in) v = static_cast<float>(3.0 * lcg.uniform());
      in[0] = -0.0f;
      std::vector<float> expected(n_out * batch), got(n_out * batch);
      std::vector<float> scratch(nn::scratch_elements(plain, batch));
      nn::forward_reference(plain, in.data(), batch, expected.data(), scratch.data());
      for (const nn::SimdLevel level : kLevels) {
        if (!nn::simd_level_available(level)) continue;
        for (const nn::MlpF32* mlp : {&plain, &prepared}) {
          std::fill(got.begin(), got.end(), 7.0f);
          nn::forward_at(level, *mlp, in.data(), batch, got.data(), scratch.data());
          for (std::size_t k = 0; k < got.size(); ++k) {
            ASSERT_EQ(std::bit_cast<std::uint32_t>(got[k]), std::bit_cast<std::uint32_t>(expected[k]))
                << "shape " << s << " level " << static_cast<int>(level) << (mlp == &prepared ? " by input" : "")
                << " batch " << batch << " element " << k;
          }
          ++compared;
        }
      }
    }
  }
  std::printf("compared %d runs; best level on this processor: %d\n", compared,
              static_cast<int>(nn::best_simd_level()));
  EXPECT_GT(compared, 0);
}

// Every activation in SIMD lanes is the scalar one bit for bit (tanh is tanh_f32): a 1-1 network over inputs of
// every binade, NaN, infinities and signed zeros, on every level.
TEST(MlpF32, ActivationsInLanesAreTheScalarOnes) {
  std::vector<float> in;
  for (std::uint64_t b = 0; b < 0x100000000ull; b += 4099)
    in.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(b)));
  for (const float v : {0.0f, -0.0f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                        std::numeric_limits<float>::quiet_NaN(), 0.75f, std::nextafter(0.75f, 0.0f), 10.0f, 9.0f}) {
    in.push_back(v);
  }
  const auto batch = static_cast<std::uint32_t>(in.size());
  const float one = 1.0f, zero = -0.0f;  // -0 + 1 x is x for every x, signed zeros included
  for (const nn::Activation kind : {nn::Activation::identity, nn::Activation::relu, nn::Activation::tanh,
                                    nn::Activation::sigmoid, nn::Activation::softplus}) {
    const nn::DenseF32 layer{1, 1, &one, &zero, kind};
    const nn::MlpF32 mlp{&layer, 1};
    std::vector<float> out(batch), scratch(nn::scratch_elements(mlp, batch));
    for (const nn::SimdLevel level : kLevels) {
      if (!nn::simd_level_available(level)) continue;
      nn::forward_at(level, mlp, in.data(), batch, out.data(), scratch.data());
      for (std::uint32_t k = 0; k < batch; ++k) {
        const float expected = nn::activate(kind, in[k]);
        if (std::isnan(expected)) {
          ASSERT_TRUE(std::isnan(out[k])) << in[k];
        } else {
          ASSERT_EQ(std::bit_cast<std::uint32_t>(out[k]), std::bit_cast<std::uint32_t>(expected))
              << "activation " << static_cast<int>(kind) << " level " << static_cast<int>(level) << " at " << in[k];
        }
      }
    }
  }
  EXPECT_EQ(nn::tanh_f32(-0.0f), nn::activate(nn::Activation::tanh, -0.0f));
}

TEST(MlpF32, TheBestLevelIsAvailable) {
  EXPECT_TRUE(nn::simd_level_available(nn::best_simd_level()));
  EXPECT_TRUE(nn::simd_level_available(nn::SimdLevel::scalar));
#if defined(__x86_64__)
  EXPECT_TRUE(nn::simd_level_available(nn::SimdLevel::sse2));
  EXPECT_NE(nn::best_simd_level(), nn::SimdLevel::scalar);
#endif
}

// floor(p / 2^shift) by integer division, rounded towards minus infinity by hand (not by a shift).
std::int64_t floor_divide(std::int64_t p, int shift) {
  const std::int64_t d = std::int64_t{1} << shift;
  std::int64_t q = p / d;
  if (p % d != 0 && p < 0) q -= 1;
  return q;
}

TEST(MlpQ16, MatchesAnIndependentReferenceOfTheDocumentedArithmetic) {
  Lcg lcg{11};
  const std::uint32_t in = 11, hidden = 32, out = 2;
  std::vector<std::int16_t> w0(in * hidden), w1(hidden * out);
  std::vector<std::int32_t> b0(hidden), b1(out), m0(hidden), m1(out);
  // |w| < 0.25 (Q14) and inputs over the whole int16 range: the accumulators stay within int32.
  for (auto& v : w0) v = static_cast<std::int16_t>(lcg.uniform() * 4096);
  for (auto& v : w1) v = static_cast<std::int16_t>(lcg.uniform() * 1024);
  for (auto& v : b0) v = static_cast<std::int32_t>(lcg.uniform() * (1 << 24));
  for (auto& v : b1) v = static_cast<std::int32_t>(lcg.uniform() * (1 << 24));
  // Multipliers of every size in [2^29, 2^31), so that every output has its own scale.
  for (auto& v : m0) v = static_cast<std::int32_t>((1u << 30) + static_cast<std::int32_t>(lcg.uniform() * (1 << 29)));
  for (auto& v : m1) v = static_cast<std::int32_t>((1u << 30) + static_cast<std::int32_t>(lcg.uniform() * (1 << 29)));
  const int s0 = 44, s1 = 45;  // about 2^-14 and 2^-15
  const nn::DenseQ16 layers[] = {{in, hidden, w0.data(), b0.data(), m0.data(), s0, 14, 12, nn::Activation::relu},
                                 {hidden, out, w1.data(), b1.data(), m1.data(), s1, 12, 10, nn::Activation::identity}};
  const nn::MlpQ16 mlp{layers, 2};
  for (const nn::DenseQ16& layer : layers) EXPECT_LT(nn::worst_case_accumulator(layer), std::int64_t{1} << 31);
  std::vector<std::int16_t> scratch(nn::scratch_elements(mlp, 1));
  for (int trial = 0; trial < 2000; ++trial) {
    std::int16_t x[11];
    for (auto& v : x) v = static_cast<std::int16_t>(lcg.uniform() * 32767);
    std::int16_t y[2];
    nn::forward(mlp, x, 1, y, scratch.data());
    // Reference: int64 sums; the product by the multiplier plus 2^31, floored by 2^32; plus 2^(shift - 33), floored
    // by 2^(shift - 32); saturation.
    std::int64_t h[32];
    for (std::uint32_t o = 0; o < hidden; ++o) {
      std::int64_t acc = b0[o];
      for (std::uint32_t i = 0; i < in; ++i) acc += static_cast<std::int64_t>(w0[o * in + i]) * x[i];
      std::int64_t q =
          floor_divide(floor_divide(acc * m0[o] + (std::int64_t{1} << 31), 32) + (1 << (s0 - 33)), s0 - 32);
      q = std::min<std::int64_t>(32767, std::max<std::int64_t>(-32768, q));
      h[o] = q > 0 ? q : 0;
    }
    for (std::uint32_t o = 0; o < out; ++o) {
      std::int64_t acc = b1[o];
      for (std::uint32_t i = 0; i < hidden; ++i) acc += static_cast<std::int64_t>(w1[o * hidden + i]) * h[i];
      std::int64_t q =
          floor_divide(floor_divide(acc * m1[o] + (std::int64_t{1} << 31), 32) + (1 << (s1 - 33)), s1 - 32);
      q = std::min<std::int64_t>(32767, std::max<std::int64_t>(-32768, q));
      ASSERT_EQ(y[o], q) << "trial " << trial << " output " << o;
    }
  }
}

TEST(ActivationFixed, SoftplusOutsideQ12IsItsTableInsideAndTheLineOutside) {
  // With 10 fractional bits: the Q3.12 table inside [-8, 8), rounded half up to Q10; x above, 0 below.
  for (int raw = -32768; raw <= 32767; ++raw) {
    const auto x = static_cast<std::int16_t>(raw);
    std::int32_t expected = 0;
    if (raw >= 8 * 1024) {
      expected = raw;
    } else if (raw >= -8 * 1024) {
      const std::int32_t t = nn::activate_fixed(nn::Activation::softplus, static_cast<std::int16_t>(raw * 4), 12);
      expected = (t + 2) / 4;  // t >= 0
    }
    ASSERT_EQ(nn::activate_fixed(nn::Activation::softplus, x, 10), expected) << raw;
  }
}

TEST(BetaHead, ParametersExceedOneAndTheMeanIsTheirRatio) {
  for (const float z0 : {-20.0f, -1.0f, 0.0f, 0.5f, 30.0f}) {
    for (const float z1 : {-20.0f, 0.0f, 2.0f, 30.0f}) {
      const nn::BetaParams p = nn::beta_head(z0, z1);
      EXPECT_GE(p.alpha, 1.0f);  // 1 + softplus(-20) = 1 + 2e-9 rounds to 1 in float32
      EXPECT_GE(p.beta, 1.0f);
      EXPECT_FLOAT_EQ(p.mean, p.alpha / (p.alpha + p.beta));
      EXPECT_GT(p.mean, 0.0f);
      EXPECT_LT(p.mean, 1.0f);
    }
  }
  EXPECT_FLOAT_EQ(nn::beta_head(0.0f, 0.0f).mean, 0.5f);
}

TEST(BetaHead, TheFixedPointMeanFollowsTheFloatMean) {
  int worst = 0;
  for (int a = -32768; a <= 32767; a += 257) {
    for (int b = -32768; b <= 32767; b += 263) {
      const float exact = nn::beta_head(a / 4096.0f, b / 4096.0f).mean;
      const int fixed = nn::beta_mean_q15(static_cast<std::int16_t>(a), static_cast<std::int16_t>(b));
      worst = std::max(worst, static_cast<int>(std::ceil(std::fabs(fixed - exact * 32768.0f))));
    }
  }
  std::printf("Beta mean, Q1.15 against float: worst %d units of 2^-15\n", worst);
  EXPECT_LE(worst, 4);  // measured: the Q12 softplus errors (3 units each) propagate through the ratio
}

}  // namespace

namespace {

// nn/ never allocates: float and fixed-point forward passes at batch 1 and 1,000 with every activation, the Beta
// head in both forms, writing and reading a model file, each inside an AllocationGuard (buffers made before).
TEST(NnAllocation, InferenceAndModelFilesAllocateNothing) {
  FloatNet net = policy_net(21);
  net.layers[1].activation = nn::Activation::sigmoid;
  const nn::MlpF32 f = net.mlp();
  std::vector<std::int16_t> wq0(11 * 32, 300), wq1(32 * 32, -200), wq2(32 * 2, 100);
  std::vector<std::int32_t> bq0(32, 1 << 12), bq1(32, -(1 << 11)), bq2(2, 0);
  std::vector<std::int32_t> m(32, 1 << 30);
  const nn::DenseQ16 fixed_layers[] = {{11, 32, wq0.data(), bq0.data(), m.data(), 42, 12, 12, nn::Activation::relu},
                                       {32, 32, wq1.data(), bq1.data(), m.data(), 42, 12, 12, nn::Activation::softplus},
                                       {32, 2, wq2.data(), bq2.data(), m.data(), 42, 12, 14, nn::Activation::tanh}};
  const nn::MlpQ16 q{fixed_layers, 3};
  constexpr std::uint32_t kBatch = 1000;
  std::vector<float> in(11 * kBatch, 0.25f), out(2 * kBatch), scratch(nn::scratch_elements(f, kBatch));
  std::vector<std::int16_t> in_q(11 * kBatch, 1024), out_q(2 * kBatch), scratch_q(nn::scratch_elements(q, kBatch));
  std::vector<std::uint8_t> file(nn::model_file_bytes(q));
  std::vector<std::uint32_t> storage(file.size() / 4 + 1);
  nn::Model model;
  nn::ModelError error;
  float checksum = 0.0f;
  {
    imin_test::AllocationGuard guard("nn/ inference and model files");
    for (const std::uint32_t batch : {1u, kBatch}) {
      nn::forward(f, in.data(), batch, out.data(), scratch.data());
      nn::forward(q, in_q.data(), batch, out_q.data(), scratch_q.data());
    }
    checksum += nn::beta_head(out[0], out[1]).mean + static_cast<float>(nn::beta_mean_q15(out_q[0], out_q[1]));
    ASSERT_EQ(nn::write_model(q, 20.0f, file.data(), file.size()), file.size());
    ASSERT_TRUE(nn::read_model(file.data(), file.size(), storage.data(), storage.size() * 4, &model, &error))
        << error.message;
    file[20] ^= 1;
    EXPECT_FALSE(nn::read_model(file.data(), file.size(), storage.data(), storage.size() * 4, &model, &error));
  }
  EXPECT_TRUE(std::isfinite(checksum));
}

}  // namespace
