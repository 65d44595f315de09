// The interpolation examples of ImIn-GAIL (DESIGN.md section 5): for every point t_i strictly between two consecutive
// sightings t_s < t_i < t_e of one vehicle, the interpolator's input [p_s, p_e, (t_i - t_s) / 100 s] (and
// (t_e - t_s) / 100 s when the gap is an input too), with p the normalised driving points of learner/driving_point.hpp.
// The downsampler builds them from generated dense trajectories, whose answers are known (the dense points); the
// expert's sparse trajectories give the same inputs with unknown answers, the points the interpolator fills in.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "learner/data/driving_point.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/rl/rollout.hpp"

namespace learner {

// Rows of the interpolator's input: both anchor points, the time since the first and, with `gap_input`, the gap.
inline int interpolator_input_size(bool gap_input) { return 2 * kDrivingPointSize + 1 + (gap_input ? 1 : 0); }

// Where an example sits: its vehicle, its time and the two sightings around it (times and indices of the anchor
// points in the source the set was built from).
struct InterpolationPlace {
  std::uint32_t ordinal = 0;
  std::int64_t time_ms = 0;
  std::int64_t start_ms = 0;
  std::int64_t end_ms = 0;
  std::size_t start = 0;
  std::size_t end = 0;
};

// Interpolation examples, one column each.
struct InterpolationSet {
  Eigen::MatrixXd inputs;                    // interpolator_input_size rows
  Eigen::MatrixXd targets;                   // kDrivingPointSize rows when the answers are known, else none
  std::vector<InterpolationPlace> places;
  // Number of examples.
  std::size_t size() const { return places.size(); }
};

// Writes the interpolator input for the gap (p_s at t_s, p_e at t_e) at time t_i (milliseconds) to `out`.
void interpolator_input(const double* p_s, const double* p_e, std::int64_t t_s_ms, std::int64_t t_i_ms,
                        std::int64_t t_e_ms, bool gap_input, double* out);

// The normalised driving points of a batch (kDrivingPointSize x samples): its features and sampled actions.
Eigen::MatrixXd generated_driving_points(const RolloutBatch& batch);

// The downsampler: the generated examples of `batch` (its normalised points `points`, generated_driving_points of
// it), from its camera sightings (RolloutBatch::sighted) and with the dense points between them as the answers;
// anchors index the batch's samples.
InterpolationSet downsample(const RolloutBatch& batch, const Eigen::MatrixXd& points, bool gap_input);

// The expert's sparse points normalised (kDrivingPointSize x points), actions x = next speed / `speed_scale_mps`.
Eigen::MatrixXd expert_driving_points(const ExpertTrajectories& sparse, double speed_scale_mps);

// What the expert's sparse data offers the interpolator.
struct ExpertGaps {
  InterpolationSet queries;                  // no targets; anchors index sparse.points
  std::int64_t interval_ms = 1000;           // the step between queries
  std::size_t vehicles = 0;
  std::size_t vehicles_without_gaps = 0;     // a single point, or sightings on consecutive steps only
};

// The points to interpolate in the expert's sparse trajectories: every multiple of `interval_ms` strictly inside
// each gap between consecutive points of one vehicle.
ExpertGaps expert_gaps(const ExpertTrajectories& sparse, double speed_scale_mps, std::int64_t interval_ms,
                       bool gap_input);

// The known answers of `queries` from a dense trajectory set of the same vehicles: the normalised dense point of
// each query's vehicle and time (speed scale as for the anchors); a query without a dense point is dropped.
InterpolationSet with_answers(const InterpolationSet& queries, const ExpertTrajectories& dense,
                              double speed_scale_mps);

}  // namespace learner
