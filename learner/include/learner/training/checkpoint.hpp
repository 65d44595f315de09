// Training checkpoints: the state of any training method between two iterations, as a list of named parts —
// networks, optimiser states, random streams and tables of numbers (a calibration's evaluations) — so that a
// resumed run equals an uninterrupted one bit for bit. One versioned little-endian binary file with a CRC-32,
// written atomically, for every method:
//
//   "IMCK" magic, u32 version (4), the method's name (u32 length, 1 to 32 bytes), u64 training seed, u64
//   iterations done, u32 part count (at most 64), then per part its name (u32 length, 1 to 64 bytes), u32 kind and
//   its content (names are words of letters, digits, '.', '_' and '-'):
//     1 network: u32 layer count (1 to nn::kMaxLayers); per layer u32 inputs, u32 outputs, u32 activation; then the
//                flat parameters as f64;
//     2 Adam:    u64 steps, u64 n, then n f64 first moments and n f64 second moments;
//     3 stream:  u64 seed, u64 stream, u64 counter;
//     4 table:   u64 rows, u64 columns (1 to 64), then rows x columns f64, row by row;
//   then u32 CRC-32 of every byte before it.
//
// Version 3 (one fixed layout shaped for TRPO, before every method shared this format) and the calibrations' JSON
// checkpoint are refused with a message that names them; their runs start over with --fresh.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/random/random_stream.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "learner/optim/adam.hpp"

namespace learner {

inline constexpr std::uint32_t kCheckpointVersion = 4;

// What a part holds.
enum class PartKind : std::uint32_t { network = 1, adam = 2, stream = 3, table = 4 };

// A named piece of a checkpoint; only the members of its kind are meaningful.
struct CheckpointPart {
  std::string name;
  PartKind kind = PartKind::network;
  TrainableMlp network;          // network
  std::uint64_t adam_steps = 0;  // Adam
  Eigen::VectorXd adam_first;
  Eigen::VectorXd adam_second;
  kernel::random::RandomStream stream{0, 0};  // stream
  std::uint64_t columns = 0;                  // table: values.size() / columns rows
  std::vector<double> values;
};

// The state of a training run between two iterations.
class Checkpoint {
 public:
  std::string method;           // the method kind's name; a method refuses another's checkpoint
  std::uint64_t seed = 0;       // the training seed; a run of another seed refuses it
  std::uint64_t iteration = 0;  // iterations (epochs, evaluations) done
  std::vector<CheckpointPart> parts;

  // Adds a part (names are unique; adding a name twice replaces the first).
  void put_network(const std::string& name, const TrainableMlp& network);
  void put_adam(const std::string& name, const Adam& adam);
  void put_stream(const std::string& name, const kernel::random::RandomStream& stream);
  void put_table(const std::string& name, std::uint64_t columns, std::vector<double> values);
  // A trained network and its optimiser: the parts `name` and `name`.adam.
  void put_trained(const std::string& name, const TrainableMlp& network, const Adam& adam);

  // Restores `into` from the part `name`, refusing a missing part, another kind, or another shape than `into`
  // has (a network's layers, an optimiser's parameter count): "the checkpoint's policy takes 12 inputs; ...";
  // `into` is unchanged when refused. (PartRestore restores several parts all or nothing.)
  kernel::Expected<void> restore_network(const std::string& name, TrainableMlp& into) const;
  kernel::Expected<void> restore_adam(const std::string& name, Adam& into) const;
  kernel::Expected<void> restore_stream(const std::string& name, kernel::random::RandomStream& into) const;
  // The values of table `name`, refusing a missing part or another column count.
  kernel::Expected<std::vector<double>> table(const std::string& name, std::uint64_t columns) const;
  // The part `name`, or null.
  const CheckpointPart* find(const std::string& name) const;
};

// Several parts of a checkpoint restored all or nothing: name each part and its target, then check() every one
// (the first that is missing or of another kind or shape is the error, in the order they were named) and assign()
// them, or apply() both. A method restores its state as
//   return PartRestore(c).network("policy", policy_).adam("policy.adam", adam_).stream("shuffle", shuffle_).apply();
class PartRestore {
 public:
  explicit PartRestore(const Checkpoint& checkpoint) : checkpoint_(checkpoint) {}
  // A network restored into `into` (its layers must be `into`'s).
  PartRestore& network(const std::string& name, TrainableMlp& into);
  // A network whose layers must be `like`'s, checked only (another object restores it).
  PartRestore& network_shaped_like(const std::string& name, const TrainableMlp& like);
  PartRestore& adam(const std::string& name, Adam& into);
  PartRestore& stream(const std::string& name, kernel::random::RandomStream& into);
  // A trained network and its optimiser (Checkpoint::put_trained's parts `name` and `name`.adam).
  PartRestore& trained(const std::string& name, TrainableMlp& network, Adam& adam);
  // Whether every named part is there and fits its target.
  kernel::Expected<void> check() const;
  // Copies every named part into its target (after a successful check()).
  void assign() const;
  // check(), then assign() if it succeeded.
  kernel::Expected<void> apply() const;

 private:
  struct Item {
    std::string name;
    PartKind kind;
    TrainableMlp* network = nullptr;
    const TrainableMlp* like = nullptr;
    Adam* adam = nullptr;
    kernel::random::RandomStream* stream = nullptr;
  };
  const Checkpoint& checkpoint_;
  std::vector<Item> items_;
};

// The checkpoint's bytes.
std::vector<std::uint8_t> encode_checkpoint(const Checkpoint& checkpoint);

// A checkpoint from its bytes; refuses, naming the field, a wrong magic or version, a bad CRC, a truncated or
// overlong file, impossible layer shapes, moments or tables of impossible sizes and repeated part names.
kernel::Expected<Checkpoint> decode_checkpoint(const std::uint8_t* bytes, std::size_t size);

// Writes the checkpoint to `path` atomically (a reader sees the old file or the new one); the error names the path.
kernel::Expected<void> save_checkpoint(const std::string& path, const Checkpoint& checkpoint);

// Reads and decodes the checkpoint at `path`; the error is "<path>: <reason>".
kernel::Expected<Checkpoint> load_checkpoint(const std::string& path);

// Why a network of the checkpoint (named `what`) does not fit one of `expected` layers, or "" when it does: the
// first difference, input count first ("the checkpoint's policy takes 12 inputs; this run's are 11").
std::string layer_mismatch(const TrainableMlp& checkpoint, const TrainableMlp& expected, const std::string& what);

}  // namespace learner
