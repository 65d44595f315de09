// The gaps of a sparse expert filled by a named method, for `imin interpolate` and the two-step variants of
// `imin train`: linear, pchip or kalman fill positions and speeds from the sightings alone (their driving points
// are the sightings' blended linearly in time); indnet runs a trained interpolator (.imn, float32 or int16) and
// places its points by their speeds.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/data/gap_filling.hpp"
#include "nn/model_file.hpp"

namespace imin_app {

// The filled gaps: the queries, a driving point (normalised) and a position and speed for each.
struct FilledGaps {
  learner::ExpertGaps gaps;
  Eigen::MatrixXd points;
  std::vector<learner::RecoveredPoint> where;
};

// Fills every gap of `sparse` (steps of `interval_ms`) by `method`; `interpolator` (named `model_path` in errors) is
// needed by indnet only and must have the interpolator's structure.
kernel::Expected<FilledGaps> fill_expert_gaps(const std::string& method, const learner::ExpertTrajectories& sparse,
                                              std::int64_t interval_ms, const nn::Model* interpolator,
                                              const std::string& model_path, double speed_scale_mps,
                                              const learner::KalmanNoise& noise = {});

// The warning for vehicles that give no gap ("" when every vehicle gives one), naming `path`.
std::string vehicles_without_gaps_warning(const learner::ExpertGaps& gaps, const std::string& path);

}  // namespace imin_app
