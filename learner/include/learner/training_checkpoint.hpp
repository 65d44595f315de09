// Training checkpoints: everything a TRPO run needs to go on exactly as if it had not stopped — the iteration
// count, both networks' layers and weights, the value function's Adam moments and step count, and the position of
// every random stream — in a versioned little-endian binary file with a CRC-32, written atomically.
//
//   "IMCK" magic, u32 version (1), u64 iteration, then policy and value networks (u32 layer count; per layer u32
//   inputs, u32 outputs, u32 activation; then the flat parameters as f64), then Adam (u64 steps, f64 first and
//   second moments, one per value parameter), then two random streams (u64 seed, stream, counter each: the
//   rollout seeds and the minibatch shuffle), then u32 count of auxiliary networks (GAIL's discriminator, ...), each
//   a network, its Adam state and its random stream as above, then u32 CRC-32 of every byte before it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/random/random_stream.hpp"
#include "learner/adam.hpp"
#include "learner/trainable_mlp.hpp"

namespace learner {

inline constexpr std::uint32_t kCheckpointVersion = 2;

// A network trained beside the policy (GAIL's discriminator), with its optimiser and random stream.
struct AuxiliaryNetwork {
  TrainableMlp network;
  std::uint64_t adam_steps = 0;
  Eigen::VectorXd adam_first;
  Eigen::VectorXd adam_second;
  kernel::random::RandomStream stream{0, 0};
};

// The state of a training run between two iterations.
struct TrainingCheckpoint {
  std::uint64_t iteration = 0;
  TrainableMlp policy;
  TrainableMlp value;
  std::uint64_t adam_steps = 0;
  Eigen::VectorXd adam_first;
  Eigen::VectorXd adam_second;
  kernel::random::RandomStream rollout_seeds{0, 0};
  kernel::random::RandomStream shuffle{0, 0};
  std::vector<AuxiliaryNetwork> auxiliary;
};

// The checkpoint's bytes.
std::vector<std::uint8_t> encode_checkpoint(const TrainingCheckpoint& checkpoint);

// A checkpoint from its bytes; refuses, naming the field, a wrong magic or version, a bad CRC, a truncated or
// overlong file, impossible layer shapes and moments of the wrong size.
kernel::Expected<TrainingCheckpoint> decode_checkpoint(const std::uint8_t* bytes, std::size_t size);

// Writes the checkpoint to `path` atomically (a reader sees the old file or the new one); the error names the path.
kernel::Expected<void> save_checkpoint(const std::string& path, const TrainingCheckpoint& checkpoint);

// Reads and decodes the checkpoint at `path`; the error is "<path>: <reason>".
kernel::Expected<TrainingCheckpoint> load_checkpoint(const std::string& path);

}  // namespace learner
