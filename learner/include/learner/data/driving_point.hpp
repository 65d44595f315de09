// Driving points as the interpolator-discriminator network sees them (DESIGN.md section 5, ImIn-GAIL): the 11
// observation features of kernel/observation_features.hpp and the action x = next speed / speed scale, each mapped
// affinely onto [-1, 1] (the range of the interpolator's tanh output) and clamped there. Speeds (features 1, 3 and 9,
// already divided by 20 m/s) span [0, 1.5], i.e. up to 30 m/s; every other feature and the action span [0, 1].
#pragma once

#include <cstdint>

#include "kernel/observation_features.hpp"

namespace learner {

// Numbers in one driving point: the features, then the action.
inline constexpr int kDrivingPointSize = kernel::kFeatureCount + 1;

// The span [0, range] of driving-point entry k before normalisation.
inline double driving_point_range(int k) { return k == 1 || k == 3 || k == 9 ? 1.5 : 1.0; }

// Entry k of a normalised point from its raw value (a feature as the policy sees it, or the action x).
inline double normalise_entry(int k, double raw) {
  const double p = 2.0 * raw / driving_point_range(k) - 1.0;
  return p < -1.0 ? -1.0 : (p > 1.0 ? 1.0 : p);
}

// The raw value of entry k from its normalised form.
inline double denormalise_entry(int k, double p) { return 0.5 * (p + 1.0) * driving_point_range(k); }

// Writes the normalised point of `features` (kFeatureCount of them) and action `x` to `out` (kDrivingPointSize).
template <class Features>
void normalise_driving_point(const Features& features, double x, double* out) {
  for (int k = 0; k < kernel::kFeatureCount; ++k) out[k] = normalise_entry(k, static_cast<double>(features[k]));
  out[kernel::kFeatureCount] = normalise_entry(kernel::kFeatureCount, x);
}

// Seconds that map to 1 in the interpolator's time inputs (t_i - t_s, and t_e - t_s when asked for).
inline constexpr double kInterpolationTimeScaleS = 100.0;

}  // namespace learner
