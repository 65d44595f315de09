// The gaps of a sparse expert, in one place (DESIGN.md section 5: ImIn-GAIL's queries, the interpolation baselines
// and the two-step variants): where the gaps are (every step strictly between two consecutive sightings of a
// vehicle, as interpolator inputs), their answers from a dense truth, and their filling by a named method — the
// recovered route position and speed at every point of every gap, by linear interpolation of position in time, by
// monotone cubic interpolation (PCHIP, Fritsch and Carlson), by a constant-velocity Kalman filter with a
// Rauch-Tung-Striebel smoother, or from interpolated driving points (a trained interpolator's, or the anchors'
// blended linearly); and a dense expert made of the observed points and the filled ones, for training on.
// expert_gaps.cpp finds and fills the gaps; gap_filling.cpp holds the filling algorithms.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/data/interpolation_set.hpp"
#include "nn/model_file.hpp"

namespace learner {

// The expert's sparse points normalised (kDrivingPointSize x points), actions x = next speed / `speed_scale_mps`.
Eigen::MatrixXd expert_driving_points(const ExpertTrajectories& sparse, double speed_scale_mps);

// What the expert's sparse data offers the interpolator.
struct ExpertGaps {
  InterpolationSet queries;         // no targets; anchors index sparse.points
  std::int64_t interval_ms = 1000;  // the step between queries
  std::size_t vehicles = 0;
  std::size_t vehicles_without_gaps = 0;  // a single point, or sightings on consecutive steps only
};

// The points to interpolate in the expert's sparse trajectories: every multiple of `interval_ms` strictly inside
// each gap between consecutive points of one vehicle.
ExpertGaps expert_gaps(const ExpertTrajectories& sparse, double speed_scale_mps, std::int64_t interval_ms,
                       bool gap_input);

// The known answers of `queries` from a dense trajectory set of the same vehicles: the normalised dense point of
// each query's vehicle and time (speed scale as for the anchors); a query without a dense point is dropped.
InterpolationSet with_answers(const InterpolationSet& queries, const ExpertTrajectories& dense, double speed_scale_mps);

// The warning for vehicles that give no gap ("" when every vehicle gives one): "N of M vehicles have a single point
// or sightings on consecutive steps only; they give no gaps to interpolate".
std::string vehicles_without_gaps_warning(const ExpertGaps& gaps);

// Where a vehicle is at a filled point.
struct RecoveredPoint {
  double route_m = 0.0;
  double speed_mps = 0.0;
};

// The constant-velocity smoother's noise: white acceleration of spectral density q (m^2/s^3), and the cameras'
// position and speed errors (standard deviations).
struct KalmanNoise {
  double acceleration_density = 3.0;  // chosen on the tuning expert (ring, scenario seed 2): flat above 3
  double position_sd_m = 1.0;
  double speed_sd_mps = 0.5;
};

// Position-based gap filling from the anchors' route positions and speeds alone, for each query of `gaps` (built
// from `sparse`): `method` is linear, pchip or kalman; any other name is refused.
kernel::Expected<std::vector<RecoveredPoint>> fill_positions(const std::string& method,
                                                             const ExpertTrajectories& sparse, const ExpertGaps& gaps,
                                                             const KalmanNoise& noise = {});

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
ExpertTrajectories filled_expert(const ExpertTrajectories& sparse, const ExpertGaps& gaps,
                                 const Eigen::MatrixXd& points, const std::vector<RecoveredPoint>& where,
                                 double speed_scale_mps);

// The filled gaps: the queries, a driving point (normalised) and a position and speed for each.
struct FilledGaps {
  ExpertGaps gaps;
  Eigen::MatrixXd points;
  std::vector<RecoveredPoint> where;
};

// Fills every gap of `sparse` (steps of `interval_ms`) by `method`: linear, pchip or kalman fill positions and
// speeds from the sightings alone (their driving points are the sightings' blended linearly in time); indnet runs
// the trained `interpolator` (float32 or int16; named `model_path` in errors; needed by indnet only, and it must
// have the interpolator's structure) and places its points by their speeds.
kernel::Expected<FilledGaps> fill_expert_gaps(const std::string& method, const ExpertTrajectories& sparse,
                                              std::int64_t interval_ms, const nn::Model* interpolator,
                                              const std::string& model_path, double speed_scale_mps,
                                              const KalmanNoise& noise = {});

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
