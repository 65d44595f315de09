#include "filled_gaps.hpp"

#include "learner/nets/indnet.hpp"
#include "learner/data/interpolator_pretraining.hpp"
#include "learner/nets/trainable_mlp.hpp"

namespace imin_app {

kernel::Expected<FilledGaps> fill_expert_gaps(const std::string& method, const learner::ExpertTrajectories& sparse,
                                              std::int64_t interval_ms, const nn::Model* interpolator,
                                              const std::string& model_path, double speed_scale_mps,
                                              const learner::KalmanNoise& noise) {
  FilledGaps out;
  if (method == "indnet") {
    if (interpolator == nullptr) return kernel::Error{"--method indnet: expected --model with a trained interpolator (.imn)"};
    // The structure check reads the float weights; an int16 model's are checked by their zeros alike.
    if (interpolator->format == nn::NumberFormat::float32) {
      const learner::TrainableMlp widened = learner::from_float_mlp(interpolator->mlp_f32());
      if (const std::string why = learner::interpolator_structure_error(widened); !why.empty()) {
        return kernel::Error{model_path + ": the network " + why + "; expected an interpolator (imin train --method imin-gail writes one)"};
      }
    }
    const std::uint32_t inputs = interpolator->format == nn::NumberFormat::float32 ? interpolator->f32[0].inputs
                                                                                    : interpolator->q16[0].inputs;
    const std::uint32_t last = interpolator->layer_count - 1;
    const std::uint32_t outputs = interpolator->format == nn::NumberFormat::float32 ? interpolator->f32[last].outputs
                                                                                     : interpolator->q16[last].outputs;
    const bool gap_input = inputs == static_cast<std::uint32_t>(learner::interpolator_input_size(true));
    if ((!gap_input && inputs != static_cast<std::uint32_t>(learner::interpolator_input_size(false))) ||
        outputs != static_cast<std::uint32_t>(learner::kDrivingPointSize)) {
      return kernel::Error{model_path + ": the network maps " + std::to_string(inputs) + " inputs to " +
                           std::to_string(outputs) + " outputs; an interpolator maps " +
                           std::to_string(learner::interpolator_input_size(false)) + " or " +
                           std::to_string(learner::interpolator_input_size(true)) + " to " +
                           std::to_string(learner::kDrivingPointSize)};
    }
    out.gaps = learner::expert_gaps(sparse, speed_scale_mps, interval_ms, gap_input);
    out.points = learner::run_interpolator(*interpolator, out.gaps.queries.inputs);
    out.where = learner::positions_of_points(sparse, out.gaps, out.points);
    return out;
  }
  out.gaps = learner::expert_gaps(sparse, speed_scale_mps, interval_ms, false);
  kernel::Expected<std::vector<learner::RecoveredPoint>> where = learner::fill_positions(method, sparse, out.gaps, noise);
  if (!where.ok()) return where.error();
  out.where = std::move(where).value();
  out.points = learner::linear_driving_points(sparse, out.gaps, speed_scale_mps);
  return out;
}

std::string vehicles_without_gaps_warning(const learner::ExpertGaps& gaps, const std::string& path) {
  if (gaps.vehicles_without_gaps == 0) return "";
  return "warning: " + path + ": " + std::to_string(gaps.vehicles_without_gaps) + " of " + std::to_string(gaps.vehicles) +
         " vehicles have a single point or sightings on consecutive steps only; they give no gaps to interpolate";
}

}  // namespace imin_app
