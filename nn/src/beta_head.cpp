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

std::int32_t beta_mean_q15(std::int16_t z0, std::int16_t z1) {
  const std::int32_t alpha = 4096 + activate_q12(Activation::softplus, z0);
  const std::int32_t beta = 4096 + activate_q12(Activation::softplus, z1);
  return static_cast<std::int32_t>((static_cast<std::int64_t>(alpha) << 15) / (alpha + beta));
}

}  // namespace nn
