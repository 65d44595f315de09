#include "learner/data/interpolation_set.hpp"

#include <algorithm>
#include <utility>

#include "learner/distributions/beta_distribution.hpp"

namespace learner {
namespace {

constexpr int K = kDrivingPointSize;

void append(InterpolationSet& set, const double* p_s, const double* p_e, const InterpolationPlace& place,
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

void trim(InterpolationSet& set, bool with_targets) {
  const auto n = static_cast<Eigen::Index>(set.size());
  set.inputs.conservativeResize(set.inputs.rows(), n);
  if (with_targets) set.targets.conservativeResize(K, n);
}

}  // namespace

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
          append(set, points.col(static_cast<Eigen::Index>(a)).data(), points.col(static_cast<Eigen::Index>(s)).data(),
                 place, gap_input, points.col(static_cast<Eigen::Index>(i)).data());
        }
      }
      last_seen = k;
    }
  }
  trim(set, true);
  return set;
}

Eigen::MatrixXd expert_driving_points(const ExpertTrajectories& sparse, double speed_scale_mps) {
  Eigen::MatrixXd points(K, static_cast<Eigen::Index>(sparse.points.size()));
  for (std::size_t s = 0; s < sparse.points.size(); ++s) {
    const ExpertPoint& p = sparse.points[s];
    normalise_driving_point(p.features, clamp_action(p.next_speed_mps / speed_scale_mps),
                            points.col(static_cast<Eigen::Index>(s)).data());
  }
  return points;
}

ExpertGaps expert_gaps(const ExpertTrajectories& sparse, double speed_scale_mps, std::int64_t interval_ms,
                       bool gap_input) {
  ExpertGaps gaps;
  gaps.interval_ms = interval_ms;
  gaps.queries.inputs.resize(interpolator_input_size(gap_input), 0);
  const Eigen::MatrixXd points = expert_driving_points(sparse, speed_scale_mps);
  const std::vector<ExpertPoint>& p = sparse.points;
  for (std::size_t first = 0; first < p.size();) {
    std::size_t last = first;
    while (last + 1 < p.size() && p[last + 1].ordinal == p[first].ordinal) ++last;
    ++gaps.vehicles;
    const std::size_t before = gaps.queries.size();
    for (std::size_t a = first; a < last; ++a) {
      const std::size_t b = a + 1;
      for (std::int64_t t = p[a].time_ms + interval_ms; t < p[b].time_ms; t += interval_ms) {
        const InterpolationPlace place{p[a].ordinal, t, p[a].time_ms, p[b].time_ms, a, b};
        append(gaps.queries, points.col(static_cast<Eigen::Index>(a)).data(),
               points.col(static_cast<Eigen::Index>(b)).data(), place, gap_input, nullptr);
      }
    }
    if (gaps.queries.size() == before) ++gaps.vehicles_without_gaps;
    first = last + 1;
  }
  trim(gaps.queries, false);
  return gaps;
}

InterpolationSet with_answers(const InterpolationSet& queries, const ExpertTrajectories& dense,
                              double speed_scale_mps) {
  // The dense point of each query (dense points are sorted by ordinal and time: a binary search each).
  const std::vector<ExpertPoint>& d = dense.points;
  std::vector<std::pair<std::size_t, const ExpertPoint*>> answered;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const InterpolationPlace& place = queries.places[q];
    const auto at = std::lower_bound(d.begin(), d.end(), place, [](const ExpertPoint& p, const InterpolationPlace& w) {
      return p.ordinal != w.ordinal ? p.ordinal < w.ordinal : p.time_ms < w.time_ms;
    });
    if (at != d.end() && at->ordinal == place.ordinal && at->time_ms == place.time_ms) answered.emplace_back(q, &*at);
  }
  InterpolationSet set;
  set.inputs.resize(queries.inputs.rows(), static_cast<Eigen::Index>(answered.size()));
  set.targets.resize(K, static_cast<Eigen::Index>(answered.size()));
  for (std::size_t k = 0; k < answered.size(); ++k) {
    const auto [q, point] = answered[k];
    const auto c = static_cast<Eigen::Index>(k);
    set.inputs.col(c) = queries.inputs.col(static_cast<Eigen::Index>(q));
    normalise_driving_point(point->features, clamp_action(point->next_speed_mps / speed_scale_mps), set.targets.col(c).data());
    set.places.push_back(queries.places[q]);
  }
  return set;
}

}  // namespace learner
