#include "nn/beta_head.hpp"

#include "nn/activation.hpp"

namespace nn {

BetaParams beta_head(float z0, float z1) {
  BetaParams p;
  p.alpha = 1.0f + activate(Activation::softplus, z0);
  p.beta = 1.0f + activate(Activation::softplus, z1);
  p.mean = p.alpha / (p.alpha + p.beta);
  return p;
}

std::int32_t beta_mean_q15(std::int16_t z0, std::int16_t z1, int frac_bits) {
  const std::int32_t one = std::int32_t{1} << frac_bits;
  const std::int32_t alpha = one + activate_fixed(Activation::softplus, z0, frac_bits);
  const std::int32_t beta = one + activate_fixed(Activation::softplus, z1, frac_bits);
  return static_cast<std::int32_t>((static_cast<std::int64_t>(alpha) << 15) / (alpha + beta));
}

}  // namespace nn
