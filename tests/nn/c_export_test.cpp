// The C kernels of nn/c_export/, which every exported C header carries, tested as themselves against nn/: the int16
// kernel's table interpolation equals nn's on all 65,536 inputs of each tabled activation, its dense layer
// equals nn's forward of the same layer bit for bit (relu, tabled and identity outputs), its Beta mean equals
// beta_mean_q15; the float32 kernel's tanh gives nn::tanh_f32's bits over a sweep of every binade, its activations
// nn::activate's, and its dense layer nn's forward.
#include <math.h>
#include <stdint.h>
#include <string.h>

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "nn/activation.hpp"
#include "nn/beta_head.hpp"
#include "nn/mlp.hpp"

namespace q16 {
// The Beta mean's softplus table, filled from nn/'s before the tests run (Tables below).
static std::int32_t imin_policy_base_softplus[512];
static std::int16_t imin_policy_step_softplus[512];
#include "imin_policy_q16.c"
}  // namespace q16

namespace f32 {
#include "imin_policy_f32.c"
}  // namespace f32

namespace {

// Uniform numbers in [0, 1) from a fixed 64-bit linear congruential sequence (nn's tests link nn/ only).
struct Uniform {
  std::uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

// The exporter's base and step tables of `kind` (apps/imin/formats/c_header_export.cpp): tanh's and sigmoid's Q16
// tables (512 intervals), softplus's Q3.12 table (256).
struct Tables {
  std::int32_t base[512];
  std::int16_t step[512];
  explicit Tables(nn::Activation kind) {
    if (const std::int32_t* t = nn::activation_table_q16(kind)) {
      for (int k = 0; k < 512; ++k) {
        base[k] = 128 * t[k] + 256;
        step[k] = static_cast<std::int16_t>(t[k + 1] - t[k]);
      }
    } else {
      const std::int16_t* q12 = nn::softplus_table_q12();
      for (int k = 0; k < 256; ++k) {
        base[k] = 256 * std::int32_t{q12[k]} + 128;
        step[k] = static_cast<std::int16_t>(q12[k + 1] - q12[k]);
      }
    }
  }
};

TEST(CExportQ16, TheTableInterpolationIsNnsOnEveryInput) {
  for (const nn::Activation kind : {nn::Activation::tanh, nn::Activation::sigmoid, nn::Activation::softplus}) {
    const Tables t(kind);
    for (int x = -32768; x <= 32767; ++x) {
      const auto v = static_cast<std::int16_t>(x);
      const std::int16_t header = kind == nn::Activation::softplus
                                      ? q16::imin_policy_interpolate(t.base, t.step, v)
                                      : q16::imin_policy_interpolate_q16(t.base, t.step, v);
      ASSERT_EQ(header, nn::activate_fixed(kind, v, kind == nn::Activation::softplus ? 12 : 14))
          << "activation " << static_cast<int>(kind) << ", x " << x;
    }
  }
}

TEST(CExportQ16, TheDenseLayerIsNnsBitForBit) {
  Uniform r{11};
  constexpr std::uint32_t kIn = 11, kOut = 7;
  std::vector<std::int16_t> w(kIn * kOut);
  union {
    std::int32_t align;
    std::int16_t v[kIn + 1];
  } x;  // 4-byte aligned, as the header's buffers are
  // The header's weights: two a word, each row padded to an even count with a zero (c_header_export.cpp).
  constexpr std::uint32_t kPairs = (kIn + 1) / 2;
  std::vector<std::int32_t> packed(kPairs * kOut);
  std::vector<std::int32_t> bias(kOut), m(kOut);
  for (std::int16_t& v : w) v = static_cast<std::int16_t>(r() * 16000.0 - 8000.0);
  for (std::uint32_t o = 0; o < kOut; ++o) {
    for (std::uint32_t j = 0; j < kPairs; ++j) {
      const auto low = static_cast<std::uint16_t>(w[o * kIn + 2 * j]);
      const auto high = static_cast<std::uint16_t>(2 * j + 1 < kIn ? w[o * kIn + 2 * j + 1] : 0);
      packed[o * kPairs + j] = static_cast<std::int32_t>(low | (std::uint32_t{high} << 16));
    }
  }
  for (std::int32_t& v : bias) v = static_cast<std::int32_t>(r() * 4e6 - 2e6);
  for (std::int32_t& v : m) v = static_cast<std::int32_t>(r() * 2147483000.0) + 1;
  const Tables tanh_tables(nn::Activation::tanh), softplus(nn::Activation::softplus);
  for (const int shift : {33, 45, 62}) {
    for (const nn::Activation kind :
         {nn::Activation::identity, nn::Activation::relu, nn::Activation::tanh, nn::Activation::softplus}) {
      for (const int frac : {9, 12, 14}) {
        if ((kind == nn::Activation::tanh) != (frac == 14)) continue;
        const nn::DenseQ16 layer{kIn,      kOut,
                                 w.data(), bias.data(),
                                 m.data(), static_cast<std::uint8_t>(shift),
                                 12,       static_cast<std::uint8_t>(frac),
                                 kind};
        const nn::MlpQ16 mlp{&layer, 1};
        const Tables& t = kind == nn::Activation::tanh ? tanh_tables : softplus;
        const bool tabled = kind == nn::Activation::tanh || kind == nn::Activation::softplus;
        const int code = kind == nn::Activation::relu ? 1 : kind == nn::Activation::tanh ? 2 : tabled ? 4 : 0;
        for (int trial = 0; trial < 200; ++trial) {
          for (std::int16_t& v : x.v) v = static_cast<std::int16_t>(r() * 65535.0 - 32768.0);
          std::int16_t expected[kOut], got[kOut];
          std::vector<std::int16_t> scratch(nn::scratch_elements(mlp, 1) + 1);
          nn::forward(mlp, x.v, 1, expected, scratch.data());
          q16::imin_policy_dense(packed.data(), bias.data(), m.data(), shift, kIn, kOut, code,
                                 tabled ? t.base : nullptr, tabled ? t.step : nullptr, frac, x.v, got);
          for (std::uint32_t o = 0; o < kOut; ++o) {
            ASSERT_EQ(got[o], expected[o]) << "shift " << shift << ", activation " << code << ", frac " << frac
                                           << ", trial " << trial << ", output " << o;
          }
        }
      }
    }
  }
}

TEST(CExportQ16, TheBetaMeanIsNnsBetaMeanQ15) {
  const Tables t(nn::Activation::softplus);
  std::memcpy(q16::imin_policy_base_softplus, t.base, sizeof t.base);
  std::memcpy(q16::imin_policy_step_softplus, t.step, sizeof t.step);
  for (const int frac : {6, 10, 12}) {
    for (int z0 = -32768; z0 <= 32767; z0 += 97) {
      for (int z1 = -32768; z1 <= 32767; z1 += 89) {
        const auto a = static_cast<std::int16_t>(z0), b = static_cast<std::int16_t>(z1);
        ASSERT_EQ(q16::imin_policy_beta_mean_q15(a, b, frac), nn::beta_mean_q15(a, b, frac))
            << z0 << ", " << z1 << ", frac " << frac;
      }
    }
  }
}

TEST(CExportF32, TanhSigmoidAndSoftplusGiveNnsBits) {
  // Every 4093rd float of every binade and sign, and the specials.
  std::size_t checked = 0;
  for (std::uint64_t bits = 0; bits <= 0xffffffffull; bits += 4093) {
    const auto u = static_cast<std::uint32_t>(bits);
    float x = 0.0f;
    std::memcpy(&x, &u, 4);
    // tanh, then the exponential and log1p through sigmoid and softplus (the kernel's own, as nn/'s).
    const float got[3] = {f32::imin_policy_tanh(x), f32::imin_policy_activate(3, x), f32::imin_policy_activate(4, x)};
    const float expected[3] = {nn::tanh_f32(x), nn::activate(nn::Activation::sigmoid, x),
                               nn::activate(nn::Activation::softplus, x)};
    for (int f = 0; f < 3; ++f) {
      std::uint32_t a = 0, e = 0;
      std::memcpy(&a, &got[f], 4);
      std::memcpy(&e, &expected[f], 4);
      if (std::isnan(expected[f])) {
        ASSERT_TRUE(std::isnan(got[f])) << std::hexfloat << x << " function " << f;
      } else {
        ASSERT_EQ(a, e) << std::hexfloat << x << " function " << f;
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 1000000u);
  for (const float x : {-30.0f, -3.5f, -0.7f, -1e-6f, 0.0f, 1e-6f, 0.25f, 2.0f, 17.0f}) {
    for (const nn::Activation kind : {nn::Activation::identity, nn::Activation::relu, nn::Activation::tanh,
                                      nn::Activation::sigmoid, nn::Activation::softplus}) {
      EXPECT_EQ(f32::imin_policy_activate(static_cast<int>(kind), x), nn::activate(kind, x)) << static_cast<int>(kind);
    }
  }
}

TEST(CExportF32, TheDenseLayerIsNnsReference) {
  Uniform r{12};
  constexpr std::uint32_t kIn = 11, kOut = 5;
  std::vector<float> w(kIn * kOut), b(kOut), x(kIn);
  for (float& v : w) v = static_cast<float>(r() * 2.0 - 1.0);
  for (float& v : b) v = static_cast<float>(r() - 0.5);
  for (float& v : x) v = static_cast<float>(r() * 3.0 - 1.5);
  for (const nn::Activation kind : {nn::Activation::identity, nn::Activation::tanh, nn::Activation::softplus}) {
    nn::DenseF32 layer;
    layer.inputs = kIn;
    layer.outputs = kOut;
    layer.weights = w.data();
    layer.bias = b.data();
    layer.activation = kind;
    const nn::MlpF32 mlp{&layer, 1};
    float expected[kOut], got[kOut];
    std::vector<float> scratch(nn::scratch_elements(mlp, 1) + 1);
    nn::forward_reference(mlp, x.data(), 1, expected, scratch.data());
    f32::imin_policy_dense(w.data(), b.data(), kIn, kOut, static_cast<int>(kind), x.data(), got);
    for (std::uint32_t o = 0; o < kOut; ++o) EXPECT_EQ(got[o], expected[o]) << static_cast<int>(kind) << ", " << o;
  }
}

}  // namespace
