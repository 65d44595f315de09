// The .imn model file: a small, self-checking container of one MLP, float32 or int16 fixed point, that host and
// controller read the same way. Little-endian throughout:
//
//   offset  size  field
//   0       4     magic "IMN1"
//   4       2     format version: 1 for float32, 2 for int16 (per-layer formats, since 2026-12-24)
//   6       1     number format: 0 float32, 1 int16 fixed point (DenseQ16)
//   7       1     layer count, 1..kMaxLayers
//   8       4     output scale, float32 (the policy's speed scale, m/s: action = Beta mean x scale)
//   12      12 L  per layer: inputs u32, outputs u32, activation u8, then 3 zero bytes (float32) or the input
//                 fractional bits u8, the output fractional bits u8 and the requantising shift u8 (int16)
//   ...           per layer: weights (outputs x inputs, row-major; f32 or i16), then biases (f32 or i32), then for
//                 int16 the requantisation multipliers (i32, one per output); each array padded with zero bytes to a
//                 multiple of 4
//   end-4   4     CRC-32 (IEEE 802.3: reflected polynomial 0xEDB88320, initial and final xor 0xFFFFFFFF) of
//                 every byte before it
//
// The reader checks all of it and refuses, with one line, a wrong magic or version, a bad CRC (a flipped bit),
// a truncated or overlong file, impossible shapes (zero or over kMaxWidth, layers that do not chain, an unknown
// activation), int16 formats that do not chain or that a table cannot take, a shift outside 33..62, a multiplier
// that is not positive, and fixed-point layers whose accumulator could overflow int32.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nn/mlp.hpp"

namespace nn {

inline constexpr std::uint16_t kModelFormatVersion = 1;     // float32 models
inline constexpr std::uint16_t kModelFormatVersionQ16 = 2;  // int16 models with per-layer formats
inline constexpr std::uint32_t kMaxLayers = 8;
inline constexpr std::uint32_t kMaxWidth = 4096;

// How a model's numbers are stored.
enum class NumberFormat : std::uint8_t { float32 = 0, q16 = 1 };

// Why a model file was refused: one line, NUL-terminated.
struct ModelError {
  char message[160] = {};
};

// A model read from a file: layer descriptors pointing into the caller's storage.
struct Model {
  NumberFormat format = NumberFormat::float32;
  float output_scale = 1.0f;
  std::uint32_t layer_count = 0;
  DenseF32 f32[kMaxLayers];
  DenseQ16 q16[kMaxLayers];
  // The network, for a float32 model.
  MlpF32 mlp_f32() const { return {f32, layer_count}; }
  // The network, for a fixed-point model.
  MlpQ16 mlp_q16() const { return {q16, layer_count}; }
};

// CRC-32 (IEEE 802.3) of `size` bytes.
std::uint32_t crc32(const std::uint8_t* bytes, std::size_t size);

// Bytes a model file of `mlp` takes.
std::size_t model_file_bytes(const MlpF32& mlp);
std::size_t model_file_bytes(const MlpQ16& mlp);

// Writes `mlp` with `output_scale` as a model file into `out` (model_file_bytes(mlp) bytes); returns the bytes
// written, 0 when `capacity` is too small.
std::size_t write_model(const MlpF32& mlp, float output_scale, std::uint8_t* out, std::size_t capacity);
std::size_t write_model(const MlpQ16& mlp, float output_scale, std::uint8_t* out, std::size_t capacity);

// Storage bytes read_model needs for the file in `bytes` (weights and biases as typed arrays, 4-byte aligned);
// 0 when even its header cannot be read, in which case read_model says why.
std::size_t model_storage_bytes(const std::uint8_t* bytes, std::size_t size);

// Checks the file in `bytes` and copies its numbers into `storage` (4-byte aligned, model_storage_bytes of it),
// filling `model`. On refusal returns false and writes the reason to `error` (prefixed by nothing: the caller
// names the file).
bool read_model(const std::uint8_t* bytes, std::size_t size, void* storage, std::size_t storage_bytes, Model* model,
                ModelError* error);

}  // namespace nn
