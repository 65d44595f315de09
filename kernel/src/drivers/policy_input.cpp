// The shape check of a policy network.
#include "kernel/policy_input.hpp"

#include <string>

#include "kernel/observation_features.hpp"

namespace kernel {

Expected<void> check_policy_network(const nn::Model& network) {
  if (network.layer_count == 0 || network.layer_count > nn::kMaxLayers) {
    return Error{"policy model: " + std::to_string(network.layer_count) + " layers; expected 1 to " +
                 std::to_string(nn::kMaxLayers)};
  }
  const bool f32 = network.format == nn::NumberFormat::float32;
  const std::uint32_t last = network.layer_count - 1;
  const std::uint32_t inputs = f32 ? network.f32[0].inputs : network.q16[0].inputs;
  const std::uint32_t outputs = f32 ? network.f32[last].outputs : network.q16[last].outputs;
  if (inputs != static_cast<std::uint32_t>(kFeatureCount) || outputs != 2) {
    return Error{"policy model: " + std::to_string(inputs) + " inputs and " + std::to_string(outputs) +
                 " outputs; expected " + std::to_string(kFeatureCount) +
                 " observation features in and the 2 Beta-head outputs out"};
  }
  return {};
}

}  // namespace kernel
