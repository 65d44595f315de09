// The observation features the policy and the discriminator see, in this order (the paper's Table "Features for a
// driving state" and its released environment; DESIGN.md section 3), each normalised as the paper's environment
// does: speeds by 20 m/s, distances by 1000 m.
//
//   0 interval (s)            4 lane length / 1000          8 leader flag (0 or 1)
//   1 own speed / 20          5 exit-lane flag (0 or 1)     9 leader speed / 20 (1 without a leader)
//   2 position on lane / 1000 6 distance to signal / 1000  10 gap to leader / 1000 (1 without a leader)
//   3 lane speed limit / 20   7 green for my movement (0 or 1)
#pragma once

#include "kernel/model.hpp"
#include "kernel/observation.hpp"

namespace kernel {

inline constexpr int kFeatureCount = 11;
inline constexpr float kSpeedNormalisation = 20.0f;      // m/s
inline constexpr float kDistanceNormalisation = 1000.0f;  // m

// Writes the kFeatureCount features of `point` (on a drivable of `model`) to `out`.
inline void observation_features(const Model& model, const DensePoint& point, float* out) {
  const Drivable& on = model.drivables[point.drivable];
  out[0] = static_cast<float>(model.interval_ms) / 1000.0f;
  out[1] = static_cast<float>(point.speed_mps) / kSpeedNormalisation;
  out[2] = static_cast<float>(point.position_m) / kDistanceNormalisation;
  out[3] = static_cast<float>(model.is_link(point.drivable) ? 0.0 : on.max_speed_mps) / kSpeedNormalisation;
  out[4] = static_cast<float>(on.length_m) / kDistanceNormalisation;
  out[5] = point.exit_lane ? 1.0f : 0.0f;
  out[6] = static_cast<float>(point.distance_to_signal_m) / kDistanceNormalisation;
  out[7] = point.green ? 1.0f : 0.0f;
  out[8] = point.has_leader ? 1.0f : 0.0f;
  out[9] = static_cast<float>(point.leader_speed_mps) / kSpeedNormalisation;
  out[10] = static_cast<float>(point.gap_m) / kDistanceNormalisation;
}

}  // namespace kernel
