// Expert data: driving points of real or simulated vehicles placed on a scenario's routes, the input of every
// imitation method and of the evaluation. Each point carries the observation features the policy would have seen
// there (kernel/observation_features.hpp), the speed driven next (the paper's action) and the distance travelled
// along the vehicle's route, so that the paper's LA and Hangzhou files compare with our runs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "learner/eval/metrics.hpp"

namespace learner {

// One expert driving point.
struct ExpertPoint {
  std::uint32_t ordinal = 0;  // the spawn of the scenario it belongs to
  std::int64_t time_ms = 0;
  std::uint32_t drivable = 0;
  double route_m = 0.0;  // distance along the vehicle's path from its start (laps added on a ring)
  double speed_mps = 0.0;
  double next_speed_mps = 0.0;  // the action, m/s
  float features[11] = {};      // as the policy sees them
  double position_m = 0.0;      // on the drivable, from its start (the paper's pos_in_lane; 0 on a filled point)
};

// The points of a set of vehicles, vehicle by vehicle (spawn ordinal), each in time order.
struct ExpertTrajectories {
  std::vector<ExpertPoint> points;

  // The observation features (11 x points) and the actions x = next speed / `speed_scale_mps`, clamped to (0, 1)
  // as the Beta log-density clamps them.
  Eigen::MatrixXd observations() const;
  std::vector<double> actions(double speed_scale_mps) const;
  // The tracks for the metrics (route distance and speed per point); a vehicle's travel time is set when
  // `completed_ordinals` lists it (1 per spawn ordinal; empty: none).
  std::vector<VehicleTrack> tracks(const std::vector<std::uint8_t>& completed_ordinals = {}) const;
};

}  // namespace learner
