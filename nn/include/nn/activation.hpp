// Activation: the element-wise functions of a layer, in float32 and in the Q3.12 fixed-point format.
#pragma once

#include <cstdint>

namespace nn {

// The activation kinds; the numeric values are part of the .imn file format.
enum class Activation : std::uint8_t { identity = 0, relu = 1, tanh = 2, sigmoid = 3, softplus = 4 };

// Whether `code` is one of the Activation values (for file readers).
constexpr bool is_activation(std::uint8_t code) { return code <= 4; }

// The activation's name in lower case ("identity", "relu", "tanh", "sigmoid", "softplus"), as messages and the
// exported C header's table names spell it; "unknown" for a value outside the enumeration.
const char* activation_name(Activation kind);

// tanh(x) in float32, nn/'s own: within 1.04 units in the last place of the exact value over every float
// (tests/nn/tanh_f32_test.cpp), odd, NaN for NaN, and the same bits in the scalar reference and in every SIMD
// kernel (nn/src/tanh_lanes.hpp has the method; it replaces libm's tanhf, which has no SIMD twin).
float tanh_f32(float x);

// e^x in float32, nn/'s own (nn/src/exp_log_f32.cpp): +inf from 89 up, 0 below -104, NaN for NaN; within
// 1.5 units in the last place over every float, subnormal results included (tests/nn/exp_log_f32_test.cpp).
float exp_f32(float x);

// log(1 + x) in float32, nn/'s own, for x >= -1 (NaN below, -inf at -1, x itself where 1 + x rounds to 1); within
// 2.11 units in the last place over every float (tests/nn/exp_log_f32_test.cpp).
float log1p_f32(float x);

// The float32 activation of `x`: tanh is tanh_f32; sigmoid is 1 / (1 + exp_f32(-x)); softplus is
// log1p_f32(exp_f32(-|x|)) + max(x, 0), log(1 + e^x) without overflow. No libm function is called.
float activate(Activation kind, float x);

// The fixed-point tables' formats: tanh and sigmoid take Q3.12 pre-activations (their domain [-8, 8), beyond which
// they are flat) and give Q1.14 outputs; softplus takes and gives Q3.12 (fewer fractional bits: activate_fixed).
inline constexpr int kActivationFracBits = 12;
inline constexpr int kTableOutputFracBits = 14;

// The Q3.12 value nearest to float `x` (round half up), saturated to the int16 range.
std::int16_t to_q12(float x);

// The 513 Q16 knots (x = -8 + k/32) that tanh and sigmoid interpolate; nullptr for the other activations.
const std::int32_t* activation_table_q16(Activation kind);

// The 257 Q3.12 knots (x = -8 + k/16) of softplus.
const std::int16_t* softplus_table_q12();

// Whether `kind` is a tanh or sigmoid table (Q3.12 in, Q1.14 out).
constexpr bool is_q16_table(Activation kind) { return kind == Activation::tanh || kind == Activation::sigmoid; }

// The fractional bits of a layer's pre-activation when its outputs have `output_frac_bits`: 12 for tanh and
// sigmoid, the outputs' own for the others.
constexpr int pre_activation_frac_bits(Activation kind, int output_frac_bits) {
  return is_q16_table(kind) ? kActivationFracBits : output_frac_bits;
}

// The largest |output| of a layer's activation in its own format: 16384 (1.0 in Q1.14) for tanh and sigmoid, the
// whole int16 range (32768) for the others; the next layer's accumulator bound uses it.
std::int32_t activation_output_bound(Activation kind);

// The activation of the pre-activation `x` of a layer whose outputs have `frac_bits` fractional bits:
// relu and identity exactly (same format); tanh and sigmoid from Q3.12 `x` to Q1.14 (frac_bits 14) by linear
// interpolation in their 513-knot Q16 tables, rounded half up; softplus by its Q3.12 table (frac_bits 12), or with
// frac_bits < 12 by that table inside [-8, 8), x itself above and 0 below (they differ from softplus by at most
// e^-8 = 3.4e-4), rounded half up to frac_bits. Worst errors against double precision over all 65,536 inputs, held
// by tests/nn/activation_test.cpp: tanh and sigmoid 2 units of 2^-14 (1.2e-4), softplus 3 units of 2^-12 (7.3e-4).
std::int16_t activate_fixed(Activation kind, std::int16_t x, int frac_bits);

// The value with `frac_bits` fractional bits nearest to float `x` (round half up), saturated to the int16 range.
std::int16_t to_fixed(float x, int frac_bits);

}  // namespace nn
