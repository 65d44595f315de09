// Generalised advantage estimation (Schulman et al., 2016; DESIGN.md section 5: gamma 0.99, lambda 0.97) over one
// vehicle's trajectory: an exit ends the return (terminal), a cut by the run's time limit is bootstrapped from the
// value of the state after the last point.
#pragma once

#include "kernel/observation.hpp"

#include <vector>

namespace learner {

// How a trajectory ends: the kernel's flag (an exit is terminal; a time-limit cut, or a trajectory that has not
// ended, is bootstrapped).
using TrajectoryEnd = kernel::TrajectoryEnd;

// One trajectory's advantages and value targets (returns).
struct Advantages {
  std::vector<double> advantage;
  std::vector<double> value_target;  // advantage + value
};

// GAE for rewards r[t] and values v[t] (same length) of one trajectory: delta_t = r_t + gamma v_(t+1) - v_t, with
// v_T = 0 after an exit and `bootstrap_value` (the value of the state after the last point) after a time-limit
// cut; A_t = sum_k (gamma lambda)^k delta_(t+k), summed from the end in a fixed order.
Advantages generalized_advantages(const std::vector<double>& rewards, const std::vector<double>& values,
                                  TrajectoryEnd end, double bootstrap_value, double gamma = 0.99, double lambda = 0.97);

// The advantages scaled to mean 0 and standard deviation 1 over all of them (population deviation; unchanged
// spread when it is 0), in index order.
void standardize(std::vector<double>& values);

}  // namespace learner
