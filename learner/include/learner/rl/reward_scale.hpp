// A running scale for rewards of no fixed range (a Wasserstein critic's scores, PS-GAIL's RewardHandler): each
// batch updates an exponential running mean and variance of the raw rewards (rate 0.01; the first batch sets
// them), and every reward is divided by the running standard deviation and clipped to [-100, 100].
#pragma once

#include <vector>

namespace learner {

class RunningRewardScale {
 public:
  static constexpr double kRate = 0.01;
  static constexpr double kClip = 100.0;

  // Updates the running moments with `rewards`, then scales and clips them in place.
  void apply(std::vector<double>& rewards);

  // The state a checkpoint keeps: {batches seen (0 or more), mean, variance}, and its restore.
  std::vector<double> state() const { return {seen_, mean_, variance_}; }
  void restore(const std::vector<double>& state);

  double standard_deviation() const;

 private:
  double seen_ = 0.0;
  double mean_ = 0.0;
  double variance_ = 1.0;
};

}  // namespace learner
