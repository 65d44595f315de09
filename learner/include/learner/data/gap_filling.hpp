// Filling the gaps of a sparse expert (DESIGN.md section 5, the interpolation baselines and the two-step variants):
// the recovered route position and speed at every point of every gap, by linear interpolation of position in time,
// by monotone cubic interpolation (PCHIP, Fritsch and Carlson), by a constant-velocity Kalman filter with a
// Rauch-Tung-Striebel smoother, or from interpolated driving points (InDNet's, or the anchors' blended linearly);
// and a dense expert made of the observed points and the filled ones, for training on.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/data/interpolation_set.hpp"

namespace learner {

// Where a vehicle is at a filled point.
struct RecoveredPoint {
  double route_m = 0.0;
  double speed_mps = 0.0;
};

// The constant-velocity smoother's noise: white acceleration of spectral density q (m^2/s^3), and the cameras'
// position and speed errors (standard deviations).
struct KalmanNoise {
  double acceleration_density = 3.0;   // chosen on the tuning expert (ring, scenario seed 2): flat above 3
  double position_sd_m = 1.0;
  double speed_sd_mps = 0.5;
};

// Position-based gap filling from the anchors' route positions and speeds alone, for each query of `gaps` (built
// from `sparse`): `method` is linear, pchip or kalman; any other name is refused.
kernel::Expected<std::vector<RecoveredPoint>> fill_positions(const std::string& method, const ExpertTrajectories& sparse,
                                                             const ExpertGaps& gaps, const KalmanNoise& noise = {});

// The anchors' normalised driving points blended linearly in time, one column per query of `gaps` (the linear
// two-step variant's points).
Eigen::MatrixXd linear_driving_points(const ExpertTrajectories& sparse, const ExpertGaps& gaps, double speed_scale_mps);

// Positions and speeds of interpolated driving points (kDrivingPointSize x queries): the speed is the point's
// speed entry; the position integrates the speeds through the gap by the trapezoid rule, from the first anchor's
// speed to the second's, scaled so that it arrives at the second anchor's position (linear when the vehicle does not
// move by those speeds).
std::vector<RecoveredPoint> positions_of_points(const ExpertTrajectories& sparse, const ExpertGaps& gaps,
                                                const Eigen::MatrixXd& points);

// The dense expert of `sparse` with every query filled: observed points as they are, filled ones with the
// features and action of `points` (denormalised; action times `speed_scale_mps` is the next speed) at `where`;
// vehicle by vehicle, in time order.
ExpertTrajectories filled_expert(const ExpertTrajectories& sparse, const ExpertGaps& gaps, const Eigen::MatrixXd& points,
                                 const std::vector<RecoveredPoint>& where, double speed_scale_mps);

// Root mean squared errors of recovered points against the dense truth at the same vehicle and time (queries the
// truth lacks are skipped).
struct RecoveryError {
  double position_m = 0.0;
  double speed_mps = 0.0;
  std::size_t points = 0;
};
RecoveryError recovery_error(const ExpertGaps& gaps, const std::vector<RecoveredPoint>& recovered,
                             const ExpertTrajectories& dense);

}  // namespace learner
