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

// Fractional bits of every fixed-point activation: values are Q3.12 in int16 (range [-8, 8), step 1/4096).
inline constexpr int kActivationFracBits = 12;

// The Q3.12 value nearest to float `x` (round half up), saturated to the int16 range.
std::int16_t to_q12(float x);

// The 257 Q3.12 knots (x = -8 + k/16) that activate_q12 interpolates for `kind`; nullptr for identity and relu.
const std::int16_t* activation_table_q12(Activation kind);

// The Q3.12 activation of Q3.12 `x`: relu exactly; tanh, sigmoid and softplus by linear interpolation in a
// 257-knot table over [-8, 8] (tools/gen-activation-tables.py), saturated outside it. Worst-case errors against
// double precision over all 65,536 inputs, held by tests/nn/activation_test.cpp: tanh 3, sigmoid 2 and softplus 3
// units of 2^-12 (7.3e-4, 4.9e-4, 7.3e-4).
std::int16_t activate_q12(Activation kind, std::int16_t x);

// The largest |output| of a layer's activation in its own format: 4096 (1.0 in Q3.12) for tanh and sigmoid, the
// whole int16 range (32768) for the others; the next layer's accumulator bound uses it.
std::int32_t activation_output_bound(Activation kind);

// The activation of `x` with `frac_bits` fractional bits, in the same format: relu and identity exactly; tanh and
// sigmoid by activate_q12 (frac_bits 12); softplus by its Q3.12 table inside [-8, 8), x itself above and 0 below
// (softplus differs from those by at most e^-8 = 3.4e-4 there), rounded half up to frac_bits (<= 12).
std::int16_t activate_fixed(Activation kind, std::int16_t x, int frac_bits);

// The value with `frac_bits` fractional bits nearest to float `x` (round half up), saturated to the int16 range.
std::int16_t to_fixed(float x, int frac_bits);

}  // namespace nn
