#include "learner/rl/reward_scale.hpp"

#include <algorithm>
#include <cmath>

namespace learner {

double RunningRewardScale::standard_deviation() const { return std::sqrt(variance_); }

void RunningRewardScale::apply(std::vector<double>& rewards) {
  if (rewards.empty()) return;
  double mean = 0.0;
  for (const double r : rewards) mean += r;
  mean /= static_cast<double>(rewards.size());
  double variance = 0.0;
  for (const double r : rewards) variance += (r - mean) * (r - mean);
  variance /= static_cast<double>(rewards.size());
  if (seen_ == 0.0) {
    mean_ = mean;
    variance_ = variance;
  } else {
    // The batch's moments about the running mean blended in: E[(r - m)^2] over the blend.
    const double new_mean = (1.0 - kRate) * mean_ + kRate * mean;
    variance_ = (1.0 - kRate) * (variance_ + (mean_ - new_mean) * (mean_ - new_mean)) +
                kRate * (variance + (mean - new_mean) * (mean - new_mean));
    mean_ = new_mean;
  }
  seen_ += 1.0;
  const double sd = std::sqrt(variance_) + 1e-8;
  for (double& r : rewards) r = std::clamp(r / sd, -kClip, kClip);
}

void RunningRewardScale::restore(const std::vector<double>& state) {
  if (state.size() != 3) return;
  seen_ = state[0];
  mean_ = state[1];
  variance_ = state[2];
}

}  // namespace learner
