// PolicyInput: the network that drives a run of the `policy` driver, and how it is used. It is an input of the run
// supplied to the Simulator (as MuJoCo passes `ctrl`), not part of the constant Model, so a training update costs
// no model build: set_policy with new weights allocates nothing once the Simulator has seen a network that wide.
#pragma once

#include <cstdint>

#include "kernel/expected.hpp"
#include "nn/model_file.hpp"

namespace kernel {

// The policy of a run.
struct PolicyInput {
  nn::Model network;              // float32 or int16; its layers point into caller memory that outlives the steps
  bool sample = false;            // draw each action from the Beta head (training) or take its mean (evaluation)
  std::uint64_t sample_seed = 0;  // the draws: vehicle k's action at tick t depends on (sample_seed, k, t) only
};

// Whether `network` fits the policy driver: kFeatureCount observation features in, the 2 Beta-head logits out.
Expected<void> check_policy_network(const nn::Model& network);

}  // namespace kernel
