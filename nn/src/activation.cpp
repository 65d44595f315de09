#include "nn/activation.hpp"

#include <cmath>

#include "tanh_lanes.hpp"

namespace nn {
namespace {

#include "activation_tables.inc"

// Linear interpolation in a 257-knot Q3.12 table with knots every 1/16 (256 Q12 units) from -8.
std::int16_t interpolate(const std::int16_t (&table)[257], std::int16_t x) {
  const std::int32_t offset = static_cast<std::int32_t>(x) + 32768;  // 0 .. 65535
  const std::int32_t knot = offset >> 8;                             // 0 .. 255
  const std::int32_t fraction = offset & 0xFF;                       // 0 .. 255 of 256
  const std::int32_t a = table[knot];
  const std::int32_t b = table[knot + 1];
  // Rounded half up: floor((a * 256 + (b - a) * fraction + 128) / 256).
  const std::int32_t scaled = a * 256 + (b - a) * fraction;
  return static_cast<std::int16_t>((scaled + 128) >> 8);
}

// Linear interpolation of a Q3.12 input in a 513-knot Q16 table with knots every 1/32 (128 Q12 units) from -8, to
// Q1.14: floor((a * 128 + (b - a) * fraction + 256) / 512), the Q16 x 128 sum rounded half up to Q14.
std::int16_t interpolate_q16(const std::int32_t (&table)[513], std::int16_t x) {
  const std::int32_t offset = static_cast<std::int32_t>(x) + 32768;  // 0 .. 65535
  const std::int32_t knot = offset >> 7;                             // 0 .. 511
  const std::int32_t fraction = offset & 0x7F;                       // 0 .. 127 of 128
  const std::int32_t a = table[knot];
  const std::int32_t b = table[knot + 1];
  return static_cast<std::int16_t>((a * 128 + (b - a) * fraction + 256) >> 9);
}

}  // namespace

float tanh_f32(float x) { return tanh_lanes(x); }

const char* activation_name(Activation kind) {
  switch (kind) {
    case Activation::identity:
      return "identity";
    case Activation::relu:
      return "relu";
    case Activation::tanh:
      return "tanh";
    case Activation::sigmoid:
      return "sigmoid";
    case Activation::softplus:
      return "softplus";
  }
  return "unknown";
}

float activate(Activation kind, float x) {
  switch (kind) {
    case Activation::identity:
      return x;
    case Activation::relu:
      return x > 0.0f ? x : 0.0f;
    case Activation::tanh:
      return tanh_f32(x);
    case Activation::sigmoid:
      return 1.0f / (1.0f + exp_f32(-x));
    case Activation::softplus:
      return log1p_f32(exp_f32(-std::fabs(x))) + (x > 0.0f ? x : 0.0f);
  }
  return x;
}

const std::int32_t* activation_table_q16(Activation kind) {
  if (kind == Activation::tanh) return kTanhQ16;
  if (kind == Activation::sigmoid) return kSigmoidQ16;
  return nullptr;
}

const std::int16_t* softplus_table_q12() { return kSoftplusQ12; }

std::int16_t to_q12(float x) { return to_fixed(x, kActivationFracBits); }

std::int16_t to_fixed(float x, int frac_bits) {
  const float scaled = std::floor(x * static_cast<float>(std::int32_t{1} << frac_bits) + 0.5f);
  if (!(scaled < 32767.0f)) return 32767;
  if (!(scaled > -32768.0f)) return -32768;
  return static_cast<std::int16_t>(scaled);
}

std::int32_t activation_output_bound(Activation kind) { return is_q16_table(kind) ? 16384 : 32768; }

std::int16_t activate_fixed(Activation kind, std::int16_t x, int frac_bits) {
  switch (kind) {
    case Activation::identity:
      return x;
    case Activation::relu:
      return x > 0 ? x : std::int16_t{0};
    case Activation::tanh:
      return interpolate_q16(kTanhQ16, x);
    case Activation::sigmoid:
      return interpolate_q16(kSigmoidQ16, x);
    case Activation::softplus:
      break;
  }
  if (frac_bits == kActivationFracBits) return interpolate(kSoftplusQ12, x);
  // softplus with p < 12 fractional bits: the table's domain [-8, 8) is [-2^(p+3), 2^(p+3)) here.
  const std::int32_t eight = std::int32_t{8} << frac_bits;
  if (x >= eight) return x;
  if (x < -eight) return 0;
  const int up = kActivationFracBits - frac_bits;
  const std::int32_t t = interpolate(kSoftplusQ12, static_cast<std::int16_t>(static_cast<std::int32_t>(x) << up));
  return static_cast<std::int16_t>((t + (std::int32_t{1} << (up - 1))) >> up);
}

}  // namespace nn
