#include "learner/training/checkpoint.hpp"

#include <cstring>

#include "hal/file.hpp"
#include "nn/model_file.hpp"

namespace learner {
namespace {

class Writer {
 public:
  void u32(std::uint32_t v) { raw(&v, 4); }
  void u64(std::uint64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void text(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void stream(const kernel::random::RandomStream& s) {
    u64(s.seed());
    u64(s.stream());
    u64(s.counter());
  }
  void network(const TrainableMlp& mlp) {
    u32(static_cast<std::uint32_t>(mlp.layers().size()));
    for (const LayerShape& l : mlp.layers()) {
      u32(l.inputs);
      u32(l.outputs);
      u32(static_cast<std::uint32_t>(l.activation));
    }
    for (Eigen::Index k = 0; k < mlp.parameters().size(); ++k) f64(mlp.parameters()[k]);
  }
  std::vector<std::uint8_t> bytes;

 private:
  // Little-endian hosts only (x86-64 and Cortex-M, like the .imn writer).
  void raw(const void* p, std::size_t n) {
    const std::size_t at = bytes.size();
    bytes.resize(at + n);
    std::memcpy(bytes.data() + at, p, n);
  }
};

class Reader {
 public:
  Reader(const std::uint8_t* bytes, std::size_t size) : bytes_(bytes), size_(size) {}
  bool u32(std::uint32_t* v, const char* field) { return raw(v, 4, field); }
  bool u64(std::uint64_t* v, const char* field) { return raw(v, 8, field); }
  bool f64(double* v, const char* field) { return raw(v, 8, field); }
  bool stream(kernel::random::RandomStream* s, const char* field) {
    std::uint64_t seed = 0, id = 0, counter = 0;
    if (!u64(&seed, field) || !u64(&id, field) || !u64(&counter, field)) return false;
    *s = kernel::random::RandomStream(seed, id, counter);
    return true;
  }
  bool text(std::string* s, const char* field) {
    std::uint32_t length = 0;
    if (!u32(&length, field)) return false;
    if (length == 0 || length > 32) {
      return fail(std::string(field) + ": " + std::to_string(length) + " characters; expected 1 to 32");
    }
    s->resize(length);
    return raw(s->data(), length, field);
  }
  // `optional`: 0 layers is accepted as an absent network.
  bool network(TrainableMlp* mlp, const std::string& name, bool optional = false) {
    std::uint32_t count = 0;
    if (!u32(&count, (name + " layer count").c_str())) return false;
    if (count == 0 && optional) {
      *mlp = TrainableMlp();
      return true;
    }
    if (count == 0 || count > nn::kMaxLayers) return fail(name + ": " + std::to_string(count) + " layers; expected 1 to " +
                                                          std::to_string(nn::kMaxLayers));
    std::vector<LayerShape> layers(count);
    for (std::uint32_t k = 0; k < count; ++k) {
      std::uint32_t activation = 0;
      const std::string at = name + " layer " + std::to_string(k);
      if (!u32(&layers[k].inputs, at.c_str()) || !u32(&layers[k].outputs, at.c_str()) || !u32(&activation, at.c_str())) {
        return false;
      }
      if (layers[k].inputs == 0 || layers[k].inputs > nn::kMaxWidth || layers[k].outputs == 0 ||
          layers[k].outputs > nn::kMaxWidth || (k > 0 && layers[k].inputs != layers[k - 1].outputs)) {
        return fail(at + ": " + std::to_string(layers[k].inputs) + " inputs and " + std::to_string(layers[k].outputs) +
                    " outputs; expected 1 to " + std::to_string(nn::kMaxWidth) + ", chained to the layer before");
      }
      if (activation > static_cast<std::uint32_t>(nn::Activation::softplus)) {
        return fail(at + ": activation " + std::to_string(activation) + "; expected 0 to 4");
      }
      layers[k].activation = static_cast<nn::Activation>(activation);
    }
    *mlp = TrainableMlp(layers);
    for (Eigen::Index k = 0; k < mlp->parameters().size(); ++k) {
      if (!f64(&mlp->parameters()[k], (name + " parameters").c_str())) return false;
    }
    return true;
  }
  bool fail(std::string message) {
    error_ = std::move(message);
    return false;
  }
  std::size_t at() const { return at_; }
  const std::string& error() const { return error_; }

 private:
  bool raw(void* p, std::size_t n, const char* field) {
    if (size_ - at_ < n) return fail(std::string("truncated at ") + field + " (byte " + std::to_string(at_) + " of " +
                                     std::to_string(size_) + ")");
    std::memcpy(p, bytes_ + at_, n);
    at_ += n;
    return true;
  }
  const std::uint8_t* bytes_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::string error_;
};

}  // namespace

std::vector<std::uint8_t> encode_checkpoint(const TrainingCheckpoint& c) {
  Writer w;
  w.u32(0x4b434d49u);  // "IMCK" read as little-endian bytes
  w.u32(kCheckpointVersion);
  w.text(c.method);
  w.u64(c.iteration);
  w.network(c.policy);
  w.network(c.value);
  w.u64(c.adam_steps);
  for (Eigen::Index k = 0; k < c.adam_first.size(); ++k) w.f64(c.adam_first[k]);
  for (Eigen::Index k = 0; k < c.adam_second.size(); ++k) w.f64(c.adam_second[k]);
  w.stream(c.rollout_seeds);
  w.stream(c.shuffle);
  w.u32(static_cast<std::uint32_t>(c.auxiliary.size()));
  for (const AuxiliaryNetwork& a : c.auxiliary) {
    w.network(a.network);
    w.u64(a.adam_steps);
    for (Eigen::Index k = 0; k < a.adam_first.size(); ++k) w.f64(a.adam_first[k]);
    for (Eigen::Index k = 0; k < a.adam_second.size(); ++k) w.f64(a.adam_second[k]);
    w.stream(a.stream);
  }
  w.u32(nn::crc32(w.bytes.data(), w.bytes.size()));
  return w.bytes;
}

kernel::Expected<TrainingCheckpoint> decode_checkpoint(const std::uint8_t* bytes, std::size_t size) {
  using kernel::Error;
  if (size < 12 || std::memcmp(bytes, "IMCK", 4) != 0) return Error{"not an imin training checkpoint (magic IMCK)"};
  std::uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, bytes + size - 4, 4);
  if (nn::crc32(bytes, size - 4) != stored_crc) return Error{"CRC-32 mismatch: the checkpoint is damaged"};
  Reader r(bytes + 4, size - 8);
  TrainingCheckpoint c;
  std::uint32_t version = 0;
  if (!r.u32(&version, "version")) return Error{r.error()};
  if (version != kCheckpointVersion) {
    return Error{"version " + std::to_string(version) + "; expected " + std::to_string(kCheckpointVersion)};
  }
  if (!r.text(&c.method, "method") || !r.u64(&c.iteration, "iteration") || !r.network(&c.policy, "policy") ||
      !r.network(&c.value, "value", true) || !r.u64(&c.adam_steps, "Adam steps")) {
    return Error{r.error()};
  }
  const TrainableMlp& optimised = c.value.layers().empty() ? c.policy : c.value;
  const auto p = static_cast<Eigen::Index>(optimised.parameter_count());
  c.adam_first.resize(p);
  c.adam_second.resize(p);
  for (Eigen::Index k = 0; k < p; ++k) {
    if (!r.f64(&c.adam_first[k], "Adam first moment")) return Error{r.error()};
  }
  for (Eigen::Index k = 0; k < p; ++k) {
    if (!r.f64(&c.adam_second[k], "Adam second moment")) return Error{r.error()};
  }
  if (!r.stream(&c.rollout_seeds, "rollout seed stream") || !r.stream(&c.shuffle, "shuffle stream")) {
    return Error{r.error()};
  }
  std::uint32_t auxiliary = 0;
  if (!r.u32(&auxiliary, "auxiliary network count")) return Error{r.error()};
  if (auxiliary > 8) return Error{"auxiliary network count " + std::to_string(auxiliary) + "; expected at most 8"};
  for (std::uint32_t k = 0; k < auxiliary; ++k) {
    AuxiliaryNetwork a;
    const std::string name = "auxiliary network " + std::to_string(k);
    if (!r.network(&a.network, name) || !r.u64(&a.adam_steps, (name + " Adam steps").c_str())) return Error{r.error()};
    const auto n = static_cast<Eigen::Index>(a.network.parameter_count());
    a.adam_first.resize(n);
    a.adam_second.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!r.f64(&a.adam_first[j], (name + " Adam first moment").c_str())) return Error{r.error()};
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!r.f64(&a.adam_second[j], (name + " Adam second moment").c_str())) return Error{r.error()};
    }
    if (!r.stream(&a.stream, (name + " stream").c_str())) return Error{r.error()};
    c.auxiliary.push_back(std::move(a));
  }
  if (r.at() != size - 8) {
    return Error{std::to_string(size - 8 - r.at()) + " bytes after the last field; expected the CRC-32"};
  }
  return c;
}

namespace {

const char* activation_name(nn::Activation a) {
  switch (a) {
    case nn::Activation::identity: return "identity";
    case nn::Activation::relu: return "relu";
    case nn::Activation::tanh: return "tanh";
    case nn::Activation::sigmoid: return "sigmoid";
    case nn::Activation::softplus: return "softplus";
  }
  return "unknown";
}

}  // namespace

std::string layer_mismatch(const TrainableMlp& checkpoint, const TrainableMlp& expected, const std::string& what) {
  const std::vector<LayerShape>& a = checkpoint.layers();
  const std::vector<LayerShape>& b = expected.layers();
  if (a.empty() != b.empty()) {
    return "the checkpoint " + std::string(a.empty() ? "has no " : "has a ") + what + "; this run " +
           (b.empty() ? "has none" : "needs one");
  }
  if (a.empty()) return "";
  if (a[0].inputs != b[0].inputs) {
    return "the checkpoint's " + what + " takes " + std::to_string(a[0].inputs) + " inputs; this run's are " +
           std::to_string(b[0].inputs);
  }
  if (a.size() != b.size()) {
    return "the checkpoint's " + what + " has " + std::to_string(a.size()) + " layers; this run's has " +
           std::to_string(b.size());
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].outputs != b[k].outputs || a[k].activation != b[k].activation) {
      return "the checkpoint's " + what + " layer " + std::to_string(k) + " has " + std::to_string(a[k].outputs) +
             " " + activation_name(a[k].activation) + " outputs; this run's has " + std::to_string(b[k].outputs) +
             " " + activation_name(b[k].activation);
    }
  }
  return "";
}

AuxiliaryNetwork auxiliary_network(const TrainableMlp& network, const Adam& adam,
                                   const kernel::random::RandomStream& stream) {
  AuxiliaryNetwork a;
  a.network = network;
  a.adam_steps = adam.steps();
  a.adam_first = adam.first_moment();
  a.adam_second = adam.second_moment();
  a.stream = stream;
  return a;
}

std::string resume_mismatch(const TrainingCheckpoint& c, const std::string& method, const TrainableMlp& policy,
                            const std::vector<std::pair<const TrainableMlp*, std::string>>& auxiliary) {
  if (c.method != method) return "the checkpoint is from " + c.method + " training, not " + method;
  // The policy first: a checkpoint made for other features says so, not that an auxiliary network differs.
  if (std::string why = layer_mismatch(c.policy, policy, "policy"); !why.empty()) return why;
  if (c.auxiliary.size() != auxiliary.size()) {
    std::string names;
    for (std::size_t k = 0; k < auxiliary.size(); ++k) names += (k == 0 ? "the " : " and the ") + auxiliary[k].second;
    return "the checkpoint has " + std::to_string(c.auxiliary.size()) + " auxiliary networks; expected " +
           std::to_string(auxiliary.size()) + ", " + names;
  }
  for (std::size_t k = 0; k < auxiliary.size(); ++k) {
    if (std::string why = layer_mismatch(c.auxiliary[k].network, *auxiliary[k].first, auxiliary[k].second); !why.empty()) {
      return why;
    }
  }
  return "";
}

kernel::Expected<void> save_checkpoint(const std::string& path, const TrainingCheckpoint& checkpoint) {
  const std::vector<std::uint8_t> bytes = encode_checkpoint(checkpoint);
  const hal::FileResult written =
      hal::write_file_atomically(path.c_str(), reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (!written.ok) return kernel::Error{path + ": cannot write the checkpoint: " + written.reason};
  return {};
}

kernel::Expected<TrainingCheckpoint> load_checkpoint(const std::string& path) {
  std::size_t size = 0;
  hal::FileResult result = hal::file_size(path.c_str(), &size);
  if (!result.ok) return kernel::Error{path + ": " + result.reason};
  std::vector<std::uint8_t> bytes(size);
  result = hal::read_file(path.c_str(), reinterpret_cast<char*>(bytes.data()), size);
  if (!result.ok) return kernel::Error{path + ": " + result.reason};
  kernel::Expected<TrainingCheckpoint> decoded = decode_checkpoint(bytes.data(), bytes.size());
  if (!decoded.ok()) return decoded.error().within(path);
  return decoded;
}

}  // namespace learner
