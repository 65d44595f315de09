#include "learner/data/interpolation_set.hpp"

#include <algorithm>
#include <utility>

#include "learner/distributions/beta_distribution.hpp"

namespace learner {
namespace {

constexpr int K = kDrivingPointSize;

}  // namespace

void add_example(InterpolationSet& set, const double* p_s, const double* p_e, const InterpolationPlace& place,
                 bool gap_input, const double* target) {
  const auto n = static_cast<Eigen::Index>(set.size());
  if (n == set.inputs.cols()) {
    const Eigen::Index grown = std::max<Eigen::Index>(64, 2 * n);
    set.inputs.conservativeResize(interpolator_input_size(gap_input), grown);
    if (target != nullptr) set.targets.conservativeResize(K, grown);
  }
  interpolator_input(p_s, p_e, place.start_ms, place.time_ms, place.end_ms, gap_input, set.inputs.col(n).data());
  if (target != nullptr) std::copy(target, target + K, set.targets.col(n).data());
  set.places.push_back(place);
}

void trim_examples(InterpolationSet& set, bool with_targets) {
  const auto n = static_cast<Eigen::Index>(set.size());
  set.inputs.conservativeResize(set.inputs.rows(), n);
  if (with_targets) set.targets.conservativeResize(K, n);
}

void interpolator_input(const double* p_s, const double* p_e, std::int64_t t_s_ms, std::int64_t t_i_ms,
                        std::int64_t t_e_ms, bool gap_input, double* out) {
  std::copy(p_s, p_s + K, out);
  std::copy(p_e, p_e + K, out + K);
  out[2 * K] = static_cast<double>(t_i_ms - t_s_ms) / 1000.0 / kInterpolationTimeScaleS;
  if (gap_input) out[2 * K + 1] = static_cast<double>(t_e_ms - t_s_ms) / 1000.0 / kInterpolationTimeScaleS;
}

Eigen::MatrixXd generated_driving_points(const RolloutBatch& batch) {
  Eigen::MatrixXd points(K, static_cast<Eigen::Index>(batch.samples()));
  for (std::size_t s = 0; s < batch.samples(); ++s) {
    const auto c = static_cast<Eigen::Index>(s);
    normalise_driving_point(batch.observations.col(c), batch.actions[s], points.col(c).data());
  }
  return points;
}

InterpolationSet downsample(const RolloutBatch& batch, const Eigen::MatrixXd& points, bool gap_input) {
  InterpolationSet set;
  set.inputs.resize(interpolator_input_size(gap_input), 0);
  set.targets.resize(K, 0);
  for (const Trajectory& t : batch.trajectories) {
    std::size_t last_seen = t.count;  // none yet
    for (std::size_t k = 0; k < t.count; ++k) {
      const std::size_t s = t.first + k;
      if (batch.sighted[s] == 0) continue;
      if (last_seen != t.count) {
        const std::size_t a = t.first + last_seen;
        for (std::size_t i = a + 1; i < s; ++i) {
          const InterpolationPlace place{t.ordinal, batch.time_ms[i], batch.time_ms[a], batch.time_ms[s], a, s};
          add_example(set, points.col(static_cast<Eigen::Index>(a)).data(),
                      points.col(static_cast<Eigen::Index>(s)).data(), place, gap_input,
                      points.col(static_cast<Eigen::Index>(i)).data());
        }
      }
      last_seen = k;
    }
  }
  trim_examples(set, true);
  return set;
}

}  // namespace learner
