#include "nn/activation.hpp"

#include <cmath>

#include "tanh_lanes.hpp"

namespace nn {
namespace {

#include "activation_tables.inc"

// Linear interpolation in a 257-knot table with knots every 1/16 (256 Q12 units) from -8.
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

const std::int16_t* activation_table_q12(Activation kind) {
  switch (kind) {
    case Activation::tanh:
      return kTanhQ12;
    case Activation::sigmoid:
      return kSigmoidQ12;
    case Activation::softplus:
      return kSoftplusQ12;
    case Activation::identity:
    case Activation::relu:
      break;
  }
  return nullptr;
}

std::int16_t to_q12(float x) {
  const float scaled = std::floor(x * 4096.0f + 0.5f);
  if (!(scaled < 32767.0f)) return 32767;
  if (!(scaled > -32768.0f)) return -32768;
  return static_cast<std::int16_t>(scaled);
}

std::int16_t activate_q12(Activation kind, std::int16_t x) {
  switch (kind) {
    case Activation::identity:
      return x;
    case Activation::relu:
      return x > 0 ? x : std::int16_t{0};
    case Activation::tanh:
      return interpolate(kTanhQ12, x);
    case Activation::sigmoid:
      return interpolate(kSigmoidQ12, x);
    case Activation::softplus:
      return interpolate(kSoftplusQ12, x);
  }
  return x;
}

}  // namespace nn
