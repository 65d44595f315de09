// The `policy` driver: the learned network drives every running vehicle. Each step, the observation features of
// all running vehicles (kernel/observation_features.hpp) go through the network as one batch; its two outputs
// become the Beta head; the next speed is the head's mean (evaluation) or a sample drawn from (seed, vehicle, tick)
// (training), times the model's output scale. A fixed-point model runs in Q3.12 and its mean in Q1.15.
#include <algorithm>
#include <cmath>

#include "drivers/drivers.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/random/vehicle_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "nn/beta_head.hpp"
#include "nn/mlp.hpp"

namespace kernel {
namespace {


class PolicyDriver final : public Driver {
 public:
  void decide(const DecideContext& context, std::span<double> next_speed) const override {
    PolicyWorkspace& w = *context.policy;
    const Model& model = context.model;
    const auto n = static_cast<std::uint32_t>(next_speed.size());
    if (n == 0) return;
    for (std::uint32_t i = 0; i < n; ++i) observation_features(model, w.points[i], w.features + i * kFeatureCount);
    const bool fixed = w.network.format == nn::NumberFormat::q16;
    if (fixed) {
      for (std::uint32_t k = 0; k < n * kFeatureCount; ++k) w.features_q12[k] = nn::to_q12(w.features[k]);
      nn::forward(w.network.mlp_q16(), w.features_q12, n, w.outputs_q12, w.scratch_q12);
    } else {
      nn::forward(w.network.mlp_f32(), w.features, n, w.outputs, w.scratch);
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      double action = 0.0;
      if (!model.policy_samples && fixed) {
        action = static_cast<double>(nn::beta_mean_q15(w.outputs_q12[2 * i], w.outputs_q12[2 * i + 1])) / 32768.0;
      } else {
        const float z0 = fixed ? static_cast<float>(w.outputs_q12[2 * i]) / 4096.0f : w.outputs[2 * i];
        const float z1 = fixed ? static_cast<float>(w.outputs_q12[2 * i + 1]) / 4096.0f : w.outputs[2 * i + 1];
        const nn::BetaParams head = nn::beta_head(z0, z1);
        if (model.policy_samples) {
          random::RandomStream stream = random::vehicle_stream(model.seed, random::VehiclePurpose::policy_sample,
                                                               w.points[i].ordinal, context.state.counters().tick);
          action = random::beta_variate(stream, head.alpha, head.beta);
        } else {
          action = head.mean;
        }
      }
      next_speed[i] = std::max(0.0, action * static_cast<double>(w.network.output_scale));
    }
  }
};

// A namespace-scope instance: built before main, so the first step registers no destructor (which allocates).
const PolicyDriver kPolicyDriver;

}  // namespace

const Driver& policy_driver() { return kPolicyDriver; }

}  // namespace kernel
