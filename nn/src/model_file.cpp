#include "nn/model_file.hpp"

#include <cstring>

#include "hal/text_writer.hpp"

namespace nn {
namespace {

constexpr std::uint8_t kMagic[4] = {'I', 'M', 'N', '1'};
constexpr std::size_t kHeaderBytes = 12;
constexpr std::size_t kLayerBytes = 12;
constexpr std::size_t kCrcBytes = 4;

std::size_t padded(std::size_t bytes) { return (bytes + 3u) & ~std::size_t{3}; }

void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(v >> (8 * k));
}
std::uint32_t get_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint32_t float_bits(float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}
float bits_float(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// Bytes of one layer's weights and biases in the file (and, padded the same way, in storage).
std::size_t weight_bytes(NumberFormat format, std::uint32_t inputs, std::uint32_t outputs) {
  const std::size_t element = format == NumberFormat::float32 ? 4 : 2;
  return padded(element * inputs * outputs);
}
// Biases (f32 or i32), and for int16 the requantisation multipliers (i32).
std::size_t bias_bytes(NumberFormat format, std::uint32_t outputs) {
  return (format == NumberFormat::float32 ? 4u : 8u) * outputs;
}
std::uint16_t version_of(NumberFormat format) {
  return format == NumberFormat::float32 ? kModelFormatVersion : kModelFormatVersionQ16;
}

template <class Layer>
std::size_t file_bytes(NumberFormat format, const Layer* layers, std::uint32_t count) {
  std::size_t bytes = kHeaderBytes + kLayerBytes * count + kCrcBytes;
  for (std::uint32_t k = 0; k < count; ++k) {
    bytes += weight_bytes(format, layers[k].inputs, layers[k].outputs) + bias_bytes(format, layers[k].outputs);
  }
  return bytes;
}

void write_header(std::uint8_t* out, NumberFormat format, std::uint32_t count, float scale) {
  std::memcpy(out, kMagic, 4);
  out[4] = static_cast<std::uint8_t>(version_of(format) & 0xFF);
  out[5] = static_cast<std::uint8_t>(version_of(format) >> 8);
  out[6] = static_cast<std::uint8_t>(format);
  out[7] = static_cast<std::uint8_t>(count);
  put_u32(out + 8, float_bits(scale));
}

// A layer record: shape and activation, then 3 zero bytes (float32) or the input and output fractional bits and
// the requantising shift (int16).
void write_layer_record(std::uint8_t* p, const DenseF32& layer) {
  put_u32(p, layer.inputs);
  put_u32(p + 4, layer.outputs);
  p[8] = static_cast<std::uint8_t>(layer.activation);
  p[9] = p[10] = p[11] = 0;
}
void write_layer_record(std::uint8_t* p, const DenseQ16& layer) {
  put_u32(p, layer.inputs);
  put_u32(p + 4, layer.outputs);
  p[8] = static_cast<std::uint8_t>(layer.activation);
  p[9] = layer.input_frac_bits;
  p[10] = layer.output_frac_bits;
  p[11] = layer.shift;
}

// Writes `format` with up to three numbers into error->message, truncating at its size. Only the two
// conversions the reasons use, "%lu" and "%08lx": the C library's snprintf would link a heap on newlib-nano.
void refuse(ModelError* error, const char* format, unsigned long a = 0, unsigned long b = 0, unsigned long c = 0) {
  if (error == nullptr) return;
  const unsigned long values[3] = {a, b, c};
  int next = 0;
  hal::TextWriter out(error->message, sizeof error->message);
  for (const char* f = format; *f != '\0'; ++f) {
    const bool decimal = std::strncmp(f, "%lu", 3) == 0;
    const bool hex8 = std::strncmp(f, "%08lx", 5) == 0;
    if (!decimal && !hex8) {
      const char one[2] = {*f, '\0'};
      out.text(one);
      continue;
    }
    const unsigned long v = next < 3 ? values[next] : 0;
    ++next;
    if (decimal) {
      out.decimal(static_cast<std::int64_t>(v));
    } else {
      out.hex(v, 8);
    }
    f += decimal ? 2 : 4;
  }
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* bytes, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= bytes[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

std::size_t model_file_bytes(const MlpF32& mlp) {
  return file_bytes(NumberFormat::float32, mlp.layers, mlp.layer_count);
}
std::size_t model_file_bytes(const MlpQ16& mlp) { return file_bytes(NumberFormat::q16, mlp.layers, mlp.layer_count); }

namespace {

void put_weight(std::uint8_t* p, float w) { put_u32(p, float_bits(w)); }
void put_weight(std::uint8_t* p, std::int16_t w) {
  const auto bits = static_cast<std::uint16_t>(w);
  p[0] = static_cast<std::uint8_t>(bits & 0xFF);
  p[1] = static_cast<std::uint8_t>(bits >> 8);
}
void put_bias(std::uint8_t* p, float b) { put_u32(p, float_bits(b)); }
void put_bias(std::uint8_t* p, std::int32_t b) { put_u32(p, static_cast<std::uint32_t>(b)); }
void put_multipliers(std::uint8_t*, const DenseF32&) {}
void put_multipliers(std::uint8_t* p, const DenseQ16& layer) {
  for (std::uint32_t o = 0; o < layer.outputs; ++o) put_u32(p + 4 * o, static_cast<std::uint32_t>(layer.multiplier[o]));
}

// Both number formats: header, layer records, each layer's weights then biases (padded), CRC.
template <class Mlp>
std::size_t write_any(NumberFormat format, const Mlp& mlp, float output_scale, std::uint8_t* out,
                      std::size_t capacity) {
  const std::size_t total = file_bytes(format, mlp.layers, mlp.layer_count);
  if (capacity < total || mlp.layer_count == 0 || mlp.layer_count > kMaxLayers) return 0;
  std::memset(out, 0, total);
  write_header(out, format, mlp.layer_count, output_scale);
  std::uint8_t* p = out + kHeaderBytes;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k, p += kLayerBytes) {
    write_layer_record(p, mlp.layers[k]);
  }
  const std::size_t element = format == NumberFormat::float32 ? 4 : 2;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const auto& layer = mlp.layers[k];
    for (std::size_t i = 0; i < static_cast<std::size_t>(layer.inputs) * layer.outputs; ++i) {
      put_weight(p + element * i, layer.weights[i]);
    }
    p += weight_bytes(format, layer.inputs, layer.outputs);
    for (std::uint32_t o = 0; o < layer.outputs; ++o) put_bias(p + 4 * o, layer.bias[o]);
    put_multipliers(p + 4 * layer.outputs, layer);
    p += bias_bytes(format, layer.outputs);
  }
  put_u32(p, crc32(out, static_cast<std::size_t>(p - out)));
  return total;
}

}  // namespace

std::size_t write_model(const MlpF32& mlp, float output_scale, std::uint8_t* out, std::size_t capacity) {
  return write_any(NumberFormat::float32, mlp, output_scale, out, capacity);
}

std::size_t write_model(const MlpQ16& mlp, float output_scale, std::uint8_t* out, std::size_t capacity) {
  return write_any(NumberFormat::q16, mlp, output_scale, out, capacity);
}

namespace {

// Checks an int16 layer record's formats: fractional bits 0..15 that chain from the layer before, the tables'
// formats (tanh and sigmoid 14, softplus at most 12) and a shift of kMinRequantShift..kMaxRequantShift.
bool check_q16_record(const std::uint8_t* r, std::uint32_t k, ModelError* error) {
  const auto activation = static_cast<Activation>(r[8]);
  if (r[9] > 15 || r[10] > 15) {
    refuse(error, "layer %lu: %lu input and %lu output fractional bits, expected 0 to 15", k, r[9], r[10]);
    return false;
  }
  if (k > 0 && r[9] != (r - kLayerBytes)[10]) {
    refuse(error, "layer %lu: %lu input fractional bits, expected %lu (the output format of the layer before)", k, r[9],
           (r - kLayerBytes)[10]);
    return false;
  }
  if ((is_q16_table(activation) && r[10] != kTableOutputFracBits) ||
      (activation == Activation::softplus && r[10] > kActivationFracBits)) {
    refuse(error,
           "layer %lu: %lu output fractional bits for activation %lu, expected 14 (tanh 2, sigmoid 3) or at "
           "most 12 (softplus 4)",
           k, r[10], r[8]);
    return false;
  }
  static_assert(kMinRequantShift == 33 && kMaxRequantShift == 62, "the message below names the range");
  if (r[11] < kMinRequantShift || r[11] > kMaxRequantShift) {
    refuse(error, "layer %lu: requantising shift %lu, expected 33 to 62", k, r[11]);
    return false;
  }
  return true;
}

// Checks the header and the layer records; on success stores the expected total file size.
bool check_structure(const std::uint8_t* bytes, std::size_t size, std::size_t* total, ModelError* error) {
  if (size < kHeaderBytes + kCrcBytes) {
    refuse(error, "truncated: %lu bytes, expected at least %lu for the header", size, kHeaderBytes + kCrcBytes);
    return false;
  }
  if (std::memcmp(bytes, kMagic, 4) != 0) {
    refuse(error, "not an imin model: the file does not start with the magic IMN1");
    return false;
  }
  const unsigned version = static_cast<unsigned>(bytes[4]) | (static_cast<unsigned>(bytes[5]) << 8);
  if (version != kModelFormatVersion && version != kModelFormatVersionQ16) {
    refuse(error, "format version %lu, expected %lu (float32) or %lu (int16)", version, kModelFormatVersion,
           kModelFormatVersionQ16);
    return false;
  }
  if (bytes[6] > 1) {
    refuse(error, "number format %lu, expected 0 (float32) or 1 (int16 fixed point)", bytes[6]);
    return false;
  }
  const auto format = static_cast<NumberFormat>(bytes[6]);
  if (version != version_of(format)) {
    refuse(error,
           format == NumberFormat::q16
               ? "an int16 model of format version %lu (Q3.12 everywhere, before per-layer formats), expected %lu: "
                 "export it again from its float32 model"
               : "a float32 model of format version %lu, expected %lu",
           version, version_of(format));
    return false;
  }
  const std::uint32_t count = bytes[7];
  if (count == 0 || count > kMaxLayers) {
    refuse(error, "%lu layers, expected 1 to %lu", count, kMaxLayers);
    return false;
  }
  if (size < kHeaderBytes + kLayerBytes * count + kCrcBytes) {
    refuse(error, "truncated: %lu bytes, expected at least %lu for %lu layer records", size,
           kHeaderBytes + kLayerBytes * count + kCrcBytes, count);
    return false;
  }
  std::size_t expected = kHeaderBytes + kLayerBytes * count + kCrcBytes;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::uint8_t* r = bytes + kHeaderBytes + kLayerBytes * k;
    const std::uint32_t inputs = get_u32(r);
    const std::uint32_t outputs = get_u32(r + 4);
    if (inputs == 0 || outputs == 0 || inputs > kMaxWidth || outputs > kMaxWidth) {
      refuse(error, "layer %lu: shape %lu x %lu, expected 1 to 4096 each", k, inputs, outputs);
      return false;
    }
    if (k > 0 && inputs != get_u32(r - kLayerBytes + 4)) {
      refuse(error, "layer %lu: %lu inputs, expected %lu (the outputs of the layer before)", k, inputs,
             get_u32(r - kLayerBytes + 4));
      return false;
    }
    if (!is_activation(r[8])) {
      refuse(error, "layer %lu: activation %lu, expected 0 to 4", k, r[8]);
      return false;
    }
    if (format == NumberFormat::float32 && (r[9] != 0 || r[10] != 0 || r[11] != 0)) {
      refuse(error, "layer %lu: reserved bytes are not zero", k);
      return false;
    }
    if (format == NumberFormat::q16 && !check_q16_record(r, k, error)) return false;
    expected += weight_bytes(format, inputs, outputs) + bias_bytes(format, outputs);
  }
  if (size != expected) {
    refuse(error, size < expected ? "truncated: %lu bytes, expected %lu" : "%lu bytes, expected %lu (trailing bytes)",
           size, expected);
    return false;
  }
  *total = expected;
  return true;
}

}  // namespace

std::size_t model_storage_bytes(const std::uint8_t* bytes, std::size_t size) {
  std::size_t total = 0;
  if (!check_structure(bytes, size, &total, nullptr)) return 0;
  return total - kHeaderBytes - kLayerBytes * bytes[7] - kCrcBytes;  // the same padded arrays
}

bool read_model(const std::uint8_t* bytes, std::size_t size, void* storage, std::size_t storage_bytes, Model* model,
                ModelError* error) {
  std::size_t total = 0;
  if (!check_structure(bytes, size, &total, error)) return false;
  const std::uint32_t stored = get_u32(bytes + total - kCrcBytes);
  const std::uint32_t computed = crc32(bytes, total - kCrcBytes);
  if (stored != computed) {
    refuse(error, "CRC-32 mismatch (stored %08lx, computed %08lx): the file is damaged", stored, computed);
    return false;
  }
  const std::size_t needed = model_storage_bytes(bytes, size);
  if (storage == nullptr || storage_bytes < needed || (reinterpret_cast<std::uintptr_t>(storage) & 3u) != 0) {
    refuse(error, "storage of %lu bytes, expected %lu bytes aligned to 4", storage_bytes, needed);
    return false;
  }
  const auto format = static_cast<NumberFormat>(bytes[6]);
  model->format = format;
  model->output_scale = bits_float(get_u32(bytes + 8));
  model->layer_count = bytes[7];
  const std::uint8_t* p = bytes + kHeaderBytes + kLayerBytes * model->layer_count;
  auto* out = static_cast<std::uint8_t*>(storage);
  std::memcpy(out, p, needed);  // little-endian files on little-endian targets: the arrays copy as they are
  for (std::uint32_t k = 0; k < model->layer_count; ++k) {
    const std::uint8_t* r = bytes + kHeaderBytes + kLayerBytes * k;
    const std::uint32_t inputs = get_u32(r);
    const std::uint32_t outputs = get_u32(r + 4);
    const auto activation = static_cast<Activation>(r[8]);
    const std::size_t wbytes = weight_bytes(format, inputs, outputs);
    if (format == NumberFormat::float32) {
      model->f32[k] = {inputs, outputs, reinterpret_cast<const float*>(out),
                       reinterpret_cast<const float*>(out + wbytes), activation};
    } else {
      const auto* multiplier = reinterpret_cast<const std::int32_t*>(out + wbytes + 4u * outputs);
      model->q16[k] = {inputs,
                       outputs,
                       reinterpret_cast<const std::int16_t*>(out),
                       reinterpret_cast<const std::int32_t*>(out + wbytes),
                       multiplier,
                       r[11],
                       r[9],
                       r[10],
                       activation};
      for (std::uint32_t o = 0; o < outputs; ++o) {
        if (multiplier[o] <= 0) {
          refuse(error, "layer %lu: output %lu has requantisation multiplier %lu, expected 1 to 2^31 - 1", k, o,
                 static_cast<unsigned long>(static_cast<std::uint32_t>(multiplier[o])));
          return false;
        }
      }
      // Inputs of the first layer can be any int16; later ones are bounded by the activation before.
      const std::int32_t bound = k == 0 ? 32768 : activation_output_bound(model->q16[k - 1].activation);
      const std::int64_t worst = worst_case_accumulator(model->q16[k], bound);
      if (worst >= (std::int64_t{1} << 31)) {
        refuse(error, "layer %lu: its int32 accumulator can overflow (worst case %lu), expected below 2^31", k,
               static_cast<unsigned long>(worst));
        return false;
      }
    }
    out += wbytes + bias_bytes(format, outputs);
  }
  return true;
}

}  // namespace nn
