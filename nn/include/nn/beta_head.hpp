// The Beta policy head: the network's two outputs z become Beta(alpha, beta) with alpha = 1 + softplus(z0) and
// beta = 1 + softplus(z1) (both > 1, so the density is unimodal); the policy's action is a sample (training) or
// the mean alpha / (alpha + beta) (evaluation), in [0, 1], times the speed scale.
#pragma once

#include <cstdint>

namespace nn {

// Beta parameters and mean from float pre-activations.
struct BetaParams {
  float alpha = 1.0f;
  float beta = 1.0f;
  float mean = 0.5f;
};

// The Beta head of two float outputs.
BetaParams beta_head(float z0, float z1);

// The Beta mean from pre-activations with `frac_bits` (<= 12) fractional bits, as Q1.15 in [0, 32768]: alpha
// and beta in that format in int32 (2^frac_bits + activate_fixed(softplus)), mean = (alpha << 15) / (alpha +
// beta), truncated.
std::int32_t beta_mean_q15(std::int16_t z0, std::int16_t z1, int frac_bits = 12);

}  // namespace nn
