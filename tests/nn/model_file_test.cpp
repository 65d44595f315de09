// The .imn reader: round trips in both number formats, and a one-line refusal for a wrong magic or version, every
// single flipped bit, every truncation length, trailing bytes, impossible shapes and overflowing accumulators.
#include "nn/model_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct SmallQ16 {
  std::vector<std::int16_t> w0 = std::vector<std::int16_t>(3 * 4), w1 = std::vector<std::int16_t>(4 * 2);
  std::vector<std::int32_t> b0 = std::vector<std::int32_t>(4), b1 = std::vector<std::int32_t>(2);
  std::vector<std::int32_t> m0 = {1 << 30, 3 << 28, 1, 2147483647}, m1 = {5 << 27, 1 << 29};
  nn::DenseQ16 layers[2];
  SmallQ16() {
    for (std::size_t i = 0; i < w0.size(); ++i) w0[i] = static_cast<std::int16_t>(100 * i - 500);
    for (std::size_t i = 0; i < w1.size(); ++i) w1[i] = static_cast<std::int16_t>(-300 * i + 900);
    b0 = {1, -2, 300, -4000};
    b1 = {12345, -54321};
    layers[0] = {3, 4, w0.data(), b0.data(), m0.data(), 43, 14, 14, nn::Activation::tanh};
    layers[1] = {4, 2, w1.data(), b1.data(), m1.data(), 44, 14, 10, nn::Activation::identity};
  }
  nn::MlpQ16 mlp() const { return {layers, 2}; }
};

std::vector<std::uint8_t> file_of(const nn::MlpQ16& mlp) {
  std::vector<std::uint8_t> bytes(nn::model_file_bytes(mlp));
  EXPECT_EQ(nn::write_model(mlp, 20.0f, bytes.data(), bytes.size()), bytes.size());
  return bytes;
}

std::string refusal(const std::vector<std::uint8_t>& bytes) {
  std::vector<std::uint32_t> storage(bytes.size() / 4 + 4);
  nn::Model model;
  nn::ModelError error;
  if (nn::read_model(bytes.data(), bytes.size(), storage.data(), storage.size() * 4, &model, &error)) return "";
  return error.message;
}

// Rewrites the CRC so that a structural change is judged by the structure checks, not by the checksum.
void reseal(std::vector<std::uint8_t>& bytes) {
  const std::uint32_t crc = nn::crc32(bytes.data(), bytes.size() - 4);
  for (int k = 0; k < 4; ++k) bytes[bytes.size() - 4 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  const char* text = "123456789";
  EXPECT_EQ(nn::crc32(reinterpret_cast<const std::uint8_t*>(text), 9), 0xCBF43926u);
}

TEST(ModelFile, Q16RoundTripIsExact) {
  const SmallQ16 net;
  const std::vector<std::uint8_t> bytes = file_of(net.mlp());
  std::vector<std::uint32_t> storage(nn::model_storage_bytes(bytes.data(), bytes.size()) / 4);
  nn::Model model;
  nn::ModelError error;
  ASSERT_TRUE(nn::read_model(bytes.data(), bytes.size(), storage.data(), storage.size() * 4, &model, &error))
      << error.message;
  ASSERT_EQ(model.format, nn::NumberFormat::q16);
  EXPECT_EQ(model.output_scale, 20.0f);
  ASSERT_EQ(model.layer_count, 2u);
  for (int k = 0; k < 2; ++k) {
    const nn::DenseQ16& a = model.q16[k];
    const nn::DenseQ16& b = net.layers[k];
    EXPECT_EQ(a.inputs, b.inputs);
    EXPECT_EQ(a.outputs, b.outputs);
    EXPECT_EQ(a.input_frac_bits, b.input_frac_bits);
    EXPECT_EQ(a.output_frac_bits, b.output_frac_bits);
    EXPECT_EQ(a.shift, b.shift);
    EXPECT_EQ(std::memcmp(a.multiplier, b.multiplier, 4u * a.outputs), 0);
    EXPECT_EQ(a.activation, b.activation);
    EXPECT_EQ(std::memcmp(a.weights, b.weights, 2u * a.inputs * a.outputs), 0);
    EXPECT_EQ(std::memcmp(a.bias, b.bias, 4u * a.outputs), 0);
  }
}

TEST(ModelFile, Float32RoundTripIsExact) {
  std::vector<float> w = {0.5f, -1.25f, 3e-8f, 7.0f, -0.0f, 1e30f}, b = {0.1f, -0.2f};
  const nn::DenseF32 layer{3, 2, w.data(), b.data(), nn::Activation::softplus};
  const nn::MlpF32 mlp{&layer, 1};
  std::vector<std::uint8_t> bytes(nn::model_file_bytes(mlp));
  ASSERT_EQ(nn::write_model(mlp, 1.5f, bytes.data(), bytes.size()), bytes.size());
  std::vector<std::uint32_t> storage(nn::model_storage_bytes(bytes.data(), bytes.size()) / 4);
  nn::Model model;
  nn::ModelError error;
  ASSERT_TRUE(nn::read_model(bytes.data(), bytes.size(), storage.data(), storage.size() * 4, &model, &error));
  EXPECT_EQ(std::memcmp(model.f32[0].weights, w.data(), w.size() * 4), 0);
  EXPECT_EQ(std::memcmp(model.f32[0].bias, b.data(), b.size() * 4), 0);
  EXPECT_EQ(model.f32[0].activation, nn::Activation::softplus);
}

TEST(ModelFile, RefusesAWrongMagicOrVersion) {
  std::vector<std::uint8_t> bytes = file_of(SmallQ16().mlp());
  std::vector<std::uint8_t> magic = bytes;
  magic[0] = 'X';
  EXPECT_EQ(refusal(magic), "not an imin model: the file does not start with the magic IMN1");
  std::vector<std::uint8_t> version = bytes;
  version[4] = 3;
  reseal(version);
  EXPECT_EQ(refusal(version), "format version 3, expected 1 (float32) or 2 (int16)");
  // An int16 file of version 1 is from before per-layer formats: its layout differs, and it must be exported again.
  version[4] = 1;
  reseal(version);
  EXPECT_EQ(refusal(version).rfind("an int16 model of format version 1 (Q3.12 everywhere", 0), 0u) << refusal(version);
}

constexpr std::size_t ModelErrorBytes() { return sizeof(nn::ModelError::message); }

TEST(ModelFile, RefusesEverySingleFlippedBit) {
  const std::vector<std::uint8_t> bytes = file_of(SmallQ16().mlp());
  for (std::size_t byte = 0; byte < bytes.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> damaged = bytes;
      damaged[byte] ^= static_cast<std::uint8_t>(1u << bit);
      EXPECT_NE(refusal(damaged), "") << "byte " << byte << " bit " << bit << " was accepted";
    }
  }
  std::vector<std::uint8_t> payload = bytes;
  payload[40] ^= 0x10;  // inside the weights: only the CRC can tell
  EXPECT_EQ(refusal(payload).rfind("CRC-32 mismatch (stored ", 0), 0u) << refusal(payload);
  // The message names both checksums as eight hex digits (nn/ formats it itself, without printf).
  char expected[ModelErrorBytes()];
  const std::uint32_t stored =
      static_cast<std::uint32_t>(payload[124]) | (static_cast<std::uint32_t>(payload[125]) << 8) |
      (static_cast<std::uint32_t>(payload[126]) << 16) | (static_cast<std::uint32_t>(payload[127]) << 24);
  std::snprintf(expected, sizeof expected, "CRC-32 mismatch (stored %08x, computed %08x): the file is damaged",
                static_cast<unsigned>(stored), static_cast<unsigned>(nn::crc32(payload.data(), 124)));
  EXPECT_EQ(refusal(payload), expected);
}

TEST(ModelFile, RefusesEveryTruncationAndTrailingBytes) {
  const std::vector<std::uint8_t> bytes = file_of(SmallQ16().mlp());
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length));
    EXPECT_EQ(refusal(cut).rfind("truncated: ", 0), 0u) << length << " bytes: " << refusal(cut);
  }
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(refusal(longer), "129 bytes, expected 128 (trailing bytes)");
}

TEST(ModelFile, RefusesImpossibleShapes) {
  const std::vector<std::uint8_t> bytes = file_of(SmallQ16().mlp());
  std::vector<std::uint8_t> zero = bytes;
  zero[12] = 0;  // layer 0 inputs
  reseal(zero);
  EXPECT_EQ(refusal(zero), "layer 0: shape 0 x 4, expected 1 to 4096 each");
  std::vector<std::uint8_t> unchained = bytes;
  unchained[24] = 5;  // layer 1 inputs
  reseal(unchained);
  EXPECT_EQ(refusal(unchained), "layer 1: 5 inputs, expected 4 (the outputs of the layer before)");
  std::vector<std::uint8_t> activation = bytes;
  activation[20] = 9;
  reseal(activation);
  EXPECT_EQ(refusal(activation), "layer 0: activation 9, expected 0 to 4");
  std::vector<std::uint8_t> layers = bytes;
  layers[7] = 0;
  reseal(layers);
  EXPECT_EQ(refusal(layers), "0 layers, expected 1 to 8");
  std::vector<std::uint8_t> frac = bytes;
  frac[21] = 16;
  reseal(frac);
  EXPECT_EQ(refusal(frac), "layer 0: 16 input and 14 output fractional bits, expected 0 to 15");
}

TEST(ModelFile, RefusesInt16FormatsThatDoNotChainOrFitTheirActivation) {
  const std::vector<std::uint8_t> bytes = file_of(SmallQ16().mlp());
  std::vector<std::uint8_t> unchained = bytes;
  unchained[33] = 12;  // layer 1 input fractional bits, after layer 0's Q1.14 outputs
  reseal(unchained);
  EXPECT_EQ(refusal(unchained),
            "layer 1: 12 input fractional bits, expected 14 (the output format of the layer before)");
  std::vector<std::uint8_t> tanh_format = bytes;
  tanh_format[22] = 13;  // layer 0 (tanh) output fractional bits
  tanh_format[33] = 13;
  reseal(tanh_format);
  EXPECT_EQ(refusal(tanh_format),
            "layer 0: 13 output fractional bits for activation 2, expected 14 (tanh 2, sigmoid 3) or at most 12 "
            "(softplus 4)");
  for (const std::uint8_t shift : {std::uint8_t{32}, std::uint8_t{63}}) {
    std::vector<std::uint8_t> shifted = bytes;
    shifted[23] = shift;
    reseal(shifted);
    EXPECT_EQ(refusal(shifted), "layer 0: requantising shift " + std::to_string(shift) + ", expected 33 to 62");
  }
  std::vector<std::uint8_t> multiplier = bytes;
  for (int k = 0; k < 4; ++k) multiplier[12 + 24 + 24 + 16 + 8 + k] = 0;  // layer 0, output 2's multiplier
  reseal(multiplier);
  EXPECT_EQ(refusal(multiplier), "layer 0: output 2 has requantisation multiplier 0, expected 1 to 2^31 - 1");
}

TEST(ModelFile, RefusesALayerWhoseAccumulatorCanOverflow) {
  std::vector<std::int16_t> w(64 * 2, 32767);
  std::vector<std::int32_t> b(2, 0);
  std::vector<std::int32_t> m(2, 1 << 30);
  const nn::DenseQ16 layer{64, 2, w.data(), b.data(), m.data(), 40, 12, 12, nn::Activation::identity};
  const std::vector<std::uint8_t> bytes = file_of({&layer, 1});
  EXPECT_EQ(refusal(bytes).rfind("layer 0: its int32 accumulator can overflow", 0), 0u) << refusal(bytes);
  // After a tanh layer the inputs are at most 16384 (1.0 in Q1.14): the same weights over 4 inputs fit there
  // (4 x 32767 x 16384 < 2^31) but not as a first layer, whose inputs can be any int16.
  std::vector<std::int16_t> w0(4, 1), w1(4 * 2, 32767);
  std::vector<std::int32_t> b0(4, 0), m0(4, 1 << 30);
  const nn::DenseQ16 two[2] = {{1, 4, w0.data(), b0.data(), m0.data(), 40, 12, 14, nn::Activation::tanh},
                               {4, 2, w1.data(), b.data(), m.data(), 40, 14, 12, nn::Activation::identity}};
  EXPECT_EQ(refusal(file_of({two, 2})), "");
  const nn::DenseQ16 first{4, 2, w1.data(), b.data(), m.data(), 40, 12, 12, nn::Activation::identity};
  EXPECT_EQ(refusal(file_of({&first, 1})).rfind("layer 0: its int32 accumulator can overflow", 0), 0u);
}

}  // namespace
