// The interpolation examples of ImIn-GAIL (DESIGN.md section 5): for every point t_i strictly between two consecutive
// sightings t_s < t_i < t_e of one vehicle, the interpolator's input [p_s, p_e, (t_i - t_s) / 100 s] (and
// (t_e - t_s) / 100 s when the gap is an input too), with p the normalised driving points of learner/driving_point.hpp.
// The downsampler builds them from generated dense trajectories, whose answers are known (the dense points); the
// expert's sparse trajectories give the same inputs with unknown answers, the points the interpolator fills in
// (learner/data/gap_filling.hpp).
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
  Eigen::MatrixXd inputs;   // interpolator_input_size rows
  Eigen::MatrixXd targets;  // kDrivingPointSize rows when the answers are known, else none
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

// Appends the example at `place` (anchors p_s, p_e) to `set`, with its answer `target` (kDrivingPointSize values)
// when not null; the set grows in blocks, so call trim_examples when done.
void add_example(InterpolationSet& set, const double* p_s, const double* p_e, const InterpolationPlace& place,
                 bool gap_input, const double* target);

// Cuts `set`'s matrices to its examples (and its targets when `with_targets`).
void trim_examples(InterpolationSet& set, bool with_targets);

}  // namespace learner
