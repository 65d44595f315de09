// Training checkpoints: everything a training run (TRPO, GAIL, BC) needs to go on exactly as if it had not stopped
// — the method, the iteration count, the networks' layers and weights, the Adam moments and step counts, and the
// position of every random stream — in a versioned little-endian binary file with a CRC-32, written atomically.
//
//   "IMCK" magic, u32 version (3), u32 length and the bytes of the method's name ("trpo", "gail", "bc"; 1 to 32
//   characters), u64 iteration, then policy and value networks (u32 layer count; per layer u32 inputs, u32
//   outputs, u32 activation; then the flat parameters as f64; a value network of 0 layers is absent, as in BC),
//   then Adam (u64 steps, f64 first and second moments, one per parameter of the value network, or of the policy
//   when there is no value network), then two random streams (u64 seed, stream, counter each: the rollout seeds
//   and the minibatch shuffle), then u32 count of auxiliary networks (GAIL's discriminator, ...), each a network,
//   its Adam state and its random stream as above, then u32 CRC-32 of every byte before it.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/random/random_stream.hpp"
#include "learner/optim/adam.hpp"
#include "learner/nets/trainable_mlp.hpp"

namespace learner {

inline constexpr std::uint32_t kCheckpointVersion = 3;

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
  std::string method = "trpo";      // which trainer wrote it; a trainer refuses another's checkpoint
  std::uint64_t iteration = 0;
  TrainableMlp policy;
  TrainableMlp value;               // no layers: the method has no value function
  // Adam of the value network, or of the policy when there is no value network.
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

// The auxiliary network record of `network` trained by `adam` with minibatch orders from `stream`.
AuxiliaryNetwork auxiliary_network(const TrainableMlp& network, const Adam& adam,
                                   const kernel::random::RandomStream& stream);

// Why `checkpoint` cannot resume a run of `method` whose policy is `policy` and whose auxiliary networks are
// `auxiliary` (each with its name, e.g. "discriminator"), or "" when it can: the method, the policy's layers, the
// count of auxiliary networks, then each one's layers.
std::string resume_mismatch(const TrainingCheckpoint& checkpoint, const std::string& method, const TrainableMlp& policy,
                            const std::vector<std::pair<const TrainableMlp*, std::string>>& auxiliary);

// Why `checkpoint` (named `what`) does not fit a network of `expected` layers, or "" when it does: the first
// difference, input count first ("the checkpoint's policy takes 12 inputs; this run's features are 11").
std::string layer_mismatch(const TrainableMlp& checkpoint, const TrainableMlp& expected, const std::string& what);

}  // namespace learner
