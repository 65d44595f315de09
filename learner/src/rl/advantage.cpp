#include "learner/rl/advantage.hpp"

#include <cmath>

namespace learner {

Advantages generalized_advantages(const std::vector<double>& rewards, const std::vector<double>& values,
                                  TrajectoryEnd end, double bootstrap_value, double gamma, double lambda) {
  const std::size_t n = rewards.size();
  Advantages out;
  out.advantage.assign(n, 0.0);
  out.value_target.assign(n, 0.0);
  double next_value = end == TrajectoryEnd::exit ? 0.0 : bootstrap_value;
  double running = 0.0;
  for (std::size_t t = n; t-- > 0;) {
    const double delta = rewards[t] + gamma * next_value - values[t];
    running = delta + gamma * lambda * running;
    out.advantage[t] = running;
    out.value_target[t] = running + values[t];
    next_value = values[t];
  }
  return out;
}

void standardize(std::vector<double>& values) {
  if (values.empty()) return;
  double mean = 0.0;
  for (const double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double variance = 0.0;
  for (const double v : values) variance += (v - mean) * (v - mean);
  const double sd = std::sqrt(variance / static_cast<double>(values.size()));
  for (double& v : values) v = sd > 0.0 ? (v - mean) / sd : v - mean;
}

}  // namespace learner
