#include "learner/training/checkpoint.hpp"

#include <cstring>

#include "hal/file.hpp"
#include "nn/activation.hpp"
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
  bool text(std::string* s, const char* field, std::uint32_t most) {
    std::uint32_t length = 0;
    if (!u32(&length, field)) return false;
    if (length == 0 || length > most) {
      return fail(std::string(field) + ": " + std::to_string(length) + " characters; expected 1 to " +
                  std::to_string(most));
    }
    s->resize(length);
    if (!raw(s->data(), length, field)) return false;
    // A name is a word of letters, digits, '.', '_' and '-', so that every message naming it is one clear line.
    for (std::size_t k = 0; k < s->size(); ++k) {
      const char c = (*s)[k];
      const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                        c == '_' || c == '-';
      if (!word) {
        return fail(std::string(field) + ": byte " + std::to_string(k) + " (" +
                    std::to_string(static_cast<unsigned char>(c)) + ") is not a letter, digit, '.', '_' or '-'");
      }
    }
    return true;
  }
  bool network(TrainableMlp* mlp, const std::string& name) {
    std::uint32_t count = 0;
    if (!u32(&count, (name + " layer count").c_str())) return false;
    if (count == 0 || count > nn::kMaxLayers)
      return fail(name + ": " + std::to_string(count) + " layers; expected 1 to " + std::to_string(nn::kMaxLayers));
    std::vector<LayerShape> layers(count);
    for (std::uint32_t k = 0; k < count; ++k) {
      std::uint32_t activation = 0;
      const std::string at = name + " layer " + std::to_string(k);
      if (!u32(&layers[k].inputs, at.c_str()) || !u32(&layers[k].outputs, at.c_str()) ||
          !u32(&activation, at.c_str())) {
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
  std::size_t left() const { return size_ - at_; }
  const std::string& error() const { return error_; }

 private:
  bool raw(void* p, std::size_t n, const char* field) {
    if (size_ - at_ < n)
      return fail(std::string("truncated at ") + field + " (byte " + std::to_string(at_) + " of " +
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

const char* kind_name(PartKind kind) {
  switch (kind) {
    case PartKind::network:
      return "network";
    case PartKind::adam:
      return "Adam state";
    case PartKind::stream:
      return "random stream";
    case PartKind::table:
      return "table";
  }
  return "part";
}

}  // namespace

std::vector<std::uint8_t> encode_checkpoint(const Checkpoint& c) {
  Writer w;
  w.u32(0x4b434d49u);  // "IMCK" read as little-endian bytes
  w.u32(kCheckpointVersion);
  w.text(c.method);
  w.u64(c.seed);
  w.u64(c.iteration);
  w.u32(static_cast<std::uint32_t>(c.parts.size()));
  for (const CheckpointPart& p : c.parts) {
    w.text(p.name);
    w.u32(static_cast<std::uint32_t>(p.kind));
    switch (p.kind) {
      case PartKind::network:
        w.network(p.network);
        break;
      case PartKind::adam:
        w.u64(p.adam_steps);
        w.u64(static_cast<std::uint64_t>(p.adam_first.size()));
        for (Eigen::Index k = 0; k < p.adam_first.size(); ++k) w.f64(p.adam_first[k]);
        for (Eigen::Index k = 0; k < p.adam_second.size(); ++k) w.f64(p.adam_second[k]);
        break;
      case PartKind::stream:
        w.stream(p.stream);
        break;
      case PartKind::table:
        w.u64(p.columns == 0 ? 0 : p.values.size() / p.columns);
        w.u64(p.columns);
        for (const double v : p.values) w.f64(v);
        break;
    }
  }
  w.u32(nn::crc32(w.bytes.data(), w.bytes.size()));
  return w.bytes;
}

namespace {

// The content of part `p` (its name and kind already read).
bool read_part(Reader& r, CheckpointPart& p) {
  const std::string& n = p.name;
  switch (p.kind) {
    case PartKind::network:
      return r.network(&p.network, n);
    case PartKind::adam: {
      std::uint64_t count = 0;
      if (!r.u64(&p.adam_steps, (n + " steps").c_str()) || !r.u64(&count, (n + " size").c_str())) return false;
      if (count > r.left() / 16) {
        return r.fail(n + ": " + std::to_string(count) + " moments; the file holds at most " +
                      std::to_string(r.left() / 16));
      }
      p.adam_first.resize(static_cast<Eigen::Index>(count));
      p.adam_second.resize(static_cast<Eigen::Index>(count));
      for (Eigen::Index k = 0; k < p.adam_first.size(); ++k) {
        if (!r.f64(&p.adam_first[k], (n + " first moment").c_str())) return false;
      }
      for (Eigen::Index k = 0; k < p.adam_second.size(); ++k) {
        if (!r.f64(&p.adam_second[k], (n + " second moment").c_str())) return false;
      }
      return true;
    }
    case PartKind::stream:
      return r.stream(&p.stream, n.c_str());
    case PartKind::table: {
      std::uint64_t rows = 0;
      if (!r.u64(&rows, (n + " rows").c_str()) || !r.u64(&p.columns, (n + " columns").c_str())) return false;
      if (p.columns == 0 || p.columns > 64) {
        return r.fail(n + ": " + std::to_string(p.columns) + " columns; expected 1 to 64");
      }
      if (rows > r.left() / 8 / p.columns) {
        return r.fail(n + ": " + std::to_string(rows) + " rows; the file holds at most " +
                      std::to_string(r.left() / 8 / p.columns));
      }
      p.values.resize(rows * p.columns);
      for (double& v : p.values) {
        if (!r.f64(&v, (n + " values").c_str())) return false;
      }
      return true;
    }
  }
  return r.fail(n + ": kind " + std::to_string(static_cast<std::uint32_t>(p.kind)) +
                "; expected 1 (network), 2 (Adam), 3 (stream) or 4 (table)");
}

}  // namespace

kernel::Expected<Checkpoint> decode_checkpoint(const std::uint8_t* bytes, std::size_t size) {
  using kernel::Error;
  if (size > 0 && bytes[0] == '{') {
    return Error{
        "a calibration checkpoint of the JSON format (before every method shared one format); expected IMCK "
        "version " +
        std::to_string(kCheckpointVersion) + ": start over with --fresh"};
  }
  if (size < 12 || std::memcmp(bytes, "IMCK", 4) != 0) return Error{"not an imin training checkpoint (magic IMCK)"};
  std::uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, bytes + size - 4, 4);
  if (nn::crc32(bytes, size - 4) != stored_crc) return Error{"CRC-32 mismatch: the checkpoint is damaged"};
  Reader r(bytes + 4, size - 8);
  Checkpoint c;
  std::uint32_t version = 0;
  if (!r.u32(&version, "version")) return Error{r.error()};
  if (version != kCheckpointVersion) {
    return Error{"version " + std::to_string(version) + (version == 3 ? " (one layout shaped for TRPO)" : "") +
                 "; expected " + std::to_string(kCheckpointVersion) + ": start over with --fresh"};
  }
  std::uint32_t count = 0;
  if (!r.text(&c.method, "method", 32) || !r.u64(&c.seed, "seed") || !r.u64(&c.iteration, "iteration") ||
      !r.u32(&count, "part count")) {
    return Error{r.error()};
  }
  if (count > 64) return Error{"part count " + std::to_string(count) + "; expected at most 64"};
  for (std::uint32_t k = 0; k < count; ++k) {
    CheckpointPart p;
    std::uint32_t kind = 0;
    const std::string at = "part " + std::to_string(k);
    if (!r.text(&p.name, (at + " name").c_str(), 64) || !r.u32(&kind, (at + " kind").c_str())) return Error{r.error()};
    if (c.find(p.name) != nullptr) return Error{at + ": a second part named '" + p.name + "'"};
    p.kind = static_cast<PartKind>(kind);
    if (!read_part(r, p)) return Error{r.error()};
    c.parts.push_back(std::move(p));
  }
  if (r.at() != size - 8) {
    return Error{std::to_string(size - 8 - r.at()) + " bytes after the last field; expected the CRC-32"};
  }
  return c;
}

namespace {

CheckpointPart& slot(std::vector<CheckpointPart>& parts, const std::string& name, PartKind kind) {
  for (CheckpointPart& p : parts) {
    if (p.name == name) {
      p = CheckpointPart{};
      p.name = name;
      p.kind = kind;
      return p;
    }
  }
  parts.emplace_back();
  parts.back().name = name;
  parts.back().kind = kind;
  return parts.back();
}

}  // namespace

const CheckpointPart* Checkpoint::find(const std::string& name) const {
  for (const CheckpointPart& p : parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void Checkpoint::put_network(const std::string& name, const TrainableMlp& network) {
  slot(parts, name, PartKind::network).network = network;
}

void Checkpoint::put_adam(const std::string& name, const Adam& adam) {
  CheckpointPart& p = slot(parts, name, PartKind::adam);
  p.adam_steps = adam.steps();
  p.adam_first = adam.first_moment();
  p.adam_second = adam.second_moment();
}

void Checkpoint::put_trained(const std::string& name, const TrainableMlp& network, const Adam& adam) {
  put_network(name, network);
  put_adam(name + ".adam", adam);
}

void Checkpoint::put_stream(const std::string& name, const kernel::random::RandomStream& stream) {
  slot(parts, name, PartKind::stream).stream = stream;
}

void Checkpoint::put_table(const std::string& name, std::uint64_t columns, std::vector<double> values) {
  CheckpointPart& p = slot(parts, name, PartKind::table);
  p.columns = columns;
  p.values = std::move(values);
}

namespace {

kernel::Expected<const CheckpointPart*> part_of(const Checkpoint& c, const std::string& name, PartKind kind) {
  const CheckpointPart* p = c.find(name);
  if (p == nullptr) return kernel::Error{"the checkpoint has no " + std::string(kind_name(kind)) + " '" + name + "'"};
  if (p->kind != kind) {
    return kernel::Error{"the checkpoint's '" + name + "' is a " + kind_name(p->kind) + "; expected a " +
                         kind_name(kind)};
  }
  return p;
}

}  // namespace

kernel::Expected<void> Checkpoint::restore_network(const std::string& name, TrainableMlp& into) const {
  return PartRestore(*this).network(name, into).apply();
}

kernel::Expected<void> Checkpoint::restore_adam(const std::string& name, Adam& into) const {
  return PartRestore(*this).adam(name, into).apply();
}

kernel::Expected<void> Checkpoint::restore_stream(const std::string& name, kernel::random::RandomStream& into) const {
  return PartRestore(*this).stream(name, into).apply();
}

PartRestore& PartRestore::network(const std::string& name, TrainableMlp& into) {
  items_.push_back({name, PartKind::network, &into, &into, nullptr, nullptr});
  return *this;
}

PartRestore& PartRestore::network_shaped_like(const std::string& name, const TrainableMlp& like) {
  items_.push_back({name, PartKind::network, nullptr, &like, nullptr, nullptr});
  return *this;
}

PartRestore& PartRestore::trained(const std::string& name, TrainableMlp& network, Adam& adam) {
  return this->network(name, network).adam(name + ".adam", adam);
}

PartRestore& PartRestore::adam(const std::string& name, Adam& into) {
  items_.push_back({name, PartKind::adam, nullptr, nullptr, &into, nullptr});
  return *this;
}

PartRestore& PartRestore::stream(const std::string& name, kernel::random::RandomStream& into) {
  items_.push_back({name, PartKind::stream, nullptr, nullptr, nullptr, &into});
  return *this;
}

kernel::Expected<void> PartRestore::check() const {
  for (const Item& item : items_) {
    kernel::Expected<const CheckpointPart*> p = part_of(checkpoint_, item.name, item.kind);
    if (!p.ok()) return p.error();
    if (item.like != nullptr) {
      if (std::string why = layer_mismatch(p.value()->network, *item.like, item.name); !why.empty()) {
        return kernel::Error{why};
      }
    }
    if (item.adam != nullptr && p.value()->adam_first.size() != item.adam->first_moment().size()) {
      return kernel::Error{"the checkpoint's " + item.name + " has " + std::to_string(p.value()->adam_first.size()) +
                           " moments; this run's has " + std::to_string(item.adam->first_moment().size())};
    }
  }
  return {};
}

void PartRestore::assign() const {
  for (const Item& item : items_) {
    const CheckpointPart& p = *checkpoint_.find(item.name);
    if (item.network != nullptr) *item.network = p.network;
    if (item.adam != nullptr) item.adam->restore(p.adam_steps, p.adam_first, p.adam_second);
    if (item.stream != nullptr) *item.stream = p.stream;
  }
}

kernel::Expected<void> PartRestore::apply() const {
  if (kernel::Expected<void> fits = check(); !fits.ok()) return fits;
  assign();
  return {};
}

kernel::Expected<std::vector<double>> Checkpoint::table(const std::string& name, std::uint64_t columns) const {
  kernel::Expected<const CheckpointPart*> p = part_of(*this, name, PartKind::table);
  if (!p.ok()) return p.error();
  if (p.value()->columns != columns) {
    return kernel::Error{"the checkpoint's " + name + " has " + std::to_string(p.value()->columns) +
                         " columns; expected " + std::to_string(columns)};
  }
  return p.value()->values;
}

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
      return "the checkpoint's " + what + " layer " + std::to_string(k) + " has " + std::to_string(a[k].outputs) + " " +
             nn::activation_name(a[k].activation) + " outputs; this run's has " + std::to_string(b[k].outputs) + " " +
             nn::activation_name(b[k].activation);
    }
  }
  return "";
}

kernel::Expected<void> save_checkpoint(const std::string& path, const Checkpoint& checkpoint) {
  const std::vector<std::uint8_t> bytes = encode_checkpoint(checkpoint);
  const hal::FileResult written =
      hal::write_file_atomically(path.c_str(), reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (!written.ok) return kernel::Error{path + ": cannot write the checkpoint: " + written.reason};
  return {};
}

kernel::Expected<Checkpoint> load_checkpoint(const std::string& path) {
  std::size_t size = 0;
  hal::FileResult result = hal::file_size(path.c_str(), &size);
  if (!result.ok) return kernel::Error{path + ": " + result.reason};
  std::vector<std::uint8_t> bytes(size);
  result = hal::read_file(path.c_str(), reinterpret_cast<char*>(bytes.data()), size);
  if (!result.ok) return kernel::Error{path + ": " + result.reason};
  kernel::Expected<Checkpoint> decoded = decode_checkpoint(bytes.data(), bytes.size());
  if (!decoded.ok()) return decoded.error().within(path);
  return decoded;
}

}  // namespace learner
