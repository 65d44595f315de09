// The `policy` driver: the learned network drives every running vehicle. Each step, the observation features of
// all running vehicles (kernel/observation_features.hpp) go through the network as one batch; its two outputs
// become the Beta head; the action is the head's mean (evaluation) or a sample drawn from (sample seed, vehicle,
// tick) (training), and the next speed is the action times the network's output scale. A fixed-point model runs in
// its own formats (nn/mlp.hpp) and its mean in Q1.15. Each point records the features, the action and the head's alpha
// and beta.
#include <algorithm>
#include <cmath>
#include <limits>

#include "drivers/drivers.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/random/samplers.hpp"
#include "kernel/random/vehicle_stream.hpp"
#include "nn/beta_head.hpp"
#include "nn/mlp.hpp"

namespace kernel {
namespace {

class PolicyDriver final : public Driver {
 public:
  void decide(const DecideContext& context, std::span<double> next_speed) const override {
    PolicyWorkspace& w = *context.policy;
    const Model& model = context.model;
    const nn::Model& network = w.input.network;
    const auto n = static_cast<std::uint32_t>(next_speed.size());
    if (n == 0) return;
    for (std::uint32_t i = 0; i < n; ++i) observation_features(model, w.points[i], w.features + i * kFeatureCount);
    const bool fixed = network.format == nn::NumberFormat::q16;
    if (fixed) {
      const int in_frac = network.mlp_q16().input_frac_bits();
      for (std::uint32_t k = 0; k < n * kFeatureCount; ++k) w.features_q12[k] = nn::to_fixed(w.features[k], in_frac);
      nn::forward(network.mlp_q16(), w.features_q12, n, w.outputs_q12, w.scratch_q12);
    } else {
      nn::forward(network.mlp_f32(), w.features, n, w.outputs, w.scratch);
    }
    const int out_frac = fixed ? network.mlp_q16().output_frac_bits() : 0;
    const float unit = 1.0f / static_cast<float>(std::int32_t{1} << out_frac);  // exact: a power of two
    for (std::uint32_t i = 0; i < n; ++i) {
      const float z0 = fixed ? static_cast<float>(w.outputs_q12[2 * i]) * unit : w.outputs[2 * i];
      const float z1 = fixed ? static_cast<float>(w.outputs_q12[2 * i + 1]) * unit : w.outputs[2 * i + 1];
      const nn::BetaParams head = nn::beta_head(z0, z1);
      double action = head.mean;
      if (!std::isfinite(head.alpha) || !std::isfinite(head.beta)) {
        action = std::numeric_limits<double>::quiet_NaN();  // a diverged network: counted by the simulator
      } else if (w.input.sample) {
        random::RandomStream stream = random::vehicle_stream(w.input.sample_seed, random::VehiclePurpose::policy_sample,
                                                             w.points[i].ordinal, context.state.counters().tick);
        action = random::beta_variate(stream, head.alpha, head.beta);
      } else if (fixed) {
        action =
            static_cast<double>(nn::beta_mean_q15(w.outputs_q12[2 * i], w.outputs_q12[2 * i + 1], out_frac)) / 32768.0;
      }
      DensePoint& point = w.points[i];
      point.features = w.features + i * kFeatureCount;
      point.action = action;
      point.alpha = head.alpha;
      point.beta = head.beta;
      // NaN passes (std::max would turn it into 0): the simulator counts it and the run is refused.
      const double speed = action * static_cast<double>(network.output_scale);
      next_speed[i] = std::isnan(speed) ? speed : std::max(0.0, speed);
      if (model.policy_stop_lines && !std::isnan(speed)) {
        // A stop line ahead bounds the speed as it bounds Krauss's: no faster than a stop before it at the
        // vehicle's maximum deceleration allows (and no harder braking than that), then the absolute rule.
        const double stop_gap = stop_line_gap(context.sensed, i);
        if (std::isfinite(stop_gap)) {
          const double v = context.state.speed_mps()[i];
          const double decel = model.type_of(w.points[i].ordinal).max_decel_mps2;
          const double dt = context.interval_s;
          const double safe = std::max(max_safe_stop_speed_ballistic(stop_gap, v, decel, dt), v - decel * dt);
          next_speed[i] = stop_before_stop_line(context.sensed, i, v, std::min(next_speed[i], safe), dt);
        }
      }
    }
  }
};

// A namespace-scope instance: built before main, so the first step registers no destructor (which allocates).
const PolicyDriver kPolicyDriver;

}  // namespace

const Driver& policy_driver() { return kPolicyDriver; }

}  // namespace kernel
