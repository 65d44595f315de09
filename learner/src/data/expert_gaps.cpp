#include <algorithm>
#include <utility>

#include "learner/data/gap_filling.hpp"
#include "learner/data/interpolator_pretraining.hpp"
#include "learner/distributions/beta_distribution.hpp"
#include "learner/nets/indnet.hpp"

namespace learner {
namespace {

constexpr int K = kDrivingPointSize;

}  // namespace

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
        add_example(gaps.queries, points.col(static_cast<Eigen::Index>(a)).data(),
                    points.col(static_cast<Eigen::Index>(b)).data(), place, gap_input, nullptr);
      }
    }
    if (gaps.queries.size() == before) ++gaps.vehicles_without_gaps;
    first = last + 1;
  }
  trim_examples(gaps.queries, false);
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
    normalise_driving_point(point->features, clamp_action(point->next_speed_mps / speed_scale_mps),
                            set.targets.col(c).data());
    set.places.push_back(queries.places[q]);
  }
  return set;
}

std::string vehicles_without_gaps_warning(const ExpertGaps& gaps) {
  if (gaps.vehicles_without_gaps == 0) return "";
  return std::to_string(gaps.vehicles_without_gaps) + " of " + std::to_string(gaps.vehicles) +
         " vehicles have a single point or sightings on consecutive steps only; they give no gaps to interpolate";
}

kernel::Expected<FilledGaps> fill_expert_gaps(const std::string& method, const ExpertTrajectories& sparse,
                                              std::int64_t interval_ms, const nn::Model* interpolator,
                                              const std::string& model_path, double speed_scale_mps,
                                              const KalmanNoise& noise) {
  FilledGaps out;
  if (method == "indnet") {
    if (interpolator == nullptr)
      return kernel::Error{"--method indnet: expected --model with a trained interpolator (.imn)"};
    // The structure check reads the float weights; an int16 model's are checked by their zeros alike.
    if (interpolator->format == nn::NumberFormat::float32) {
      const TrainableMlp widened = from_float_mlp(interpolator->mlp_f32());
      if (const std::string why = interpolator_structure_error(widened); !why.empty()) {
        return kernel::Error{model_path + ": the network " + why +
                             "; expected an interpolator (imin train --method imin-gail writes one)"};
      }
    }
    const std::uint32_t inputs =
        interpolator->format == nn::NumberFormat::float32 ? interpolator->f32[0].inputs : interpolator->q16[0].inputs;
    const std::uint32_t last = interpolator->layer_count - 1;
    const std::uint32_t outputs = interpolator->format == nn::NumberFormat::float32 ? interpolator->f32[last].outputs
                                                                                    : interpolator->q16[last].outputs;
    const bool gap_input = inputs == static_cast<std::uint32_t>(interpolator_input_size(true));
    if ((!gap_input && inputs != static_cast<std::uint32_t>(interpolator_input_size(false))) ||
        outputs != static_cast<std::uint32_t>(kDrivingPointSize)) {
      return kernel::Error{model_path + ": the network maps " + std::to_string(inputs) + " inputs to " +
                           std::to_string(outputs) + " outputs; an interpolator maps " +
                           std::to_string(interpolator_input_size(false)) + " or " +
                           std::to_string(interpolator_input_size(true)) + " to " + std::to_string(kDrivingPointSize)};
    }
    out.gaps = expert_gaps(sparse, speed_scale_mps, interval_ms, gap_input);
    out.points = run_interpolator(*interpolator, out.gaps.queries.inputs);
    out.where = positions_of_points(sparse, out.gaps, out.points);
    return out;
  }
  out.gaps = expert_gaps(sparse, speed_scale_mps, interval_ms, false);
  kernel::Expected<std::vector<RecoveredPoint>> where = fill_positions(method, sparse, out.gaps, noise);
  if (!where.ok()) return where.error();
  out.where = std::move(where).value();
  out.points = linear_driving_points(sparse, out.gaps, speed_scale_mps);
  return out;
}

}  // namespace learner
