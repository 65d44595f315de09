// CanonicalHasher: word absorption by rotate-xor-multiply over a SplitMix64-finalised word.
#include "kernel/canonical_hash.hpp"

#include <bit>

namespace kernel {
namespace {

// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijective avalanche of one word.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9u;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBu;
  x ^= x >> 31;
  return x;
}

constexpr std::uint64_t kAbsorbMultiplier = 0x9E3779B97F4A7C15u;  // odd, so multiplication is a bijection

}  // namespace

void CanonicalHasher::add_u64(std::uint64_t value) {
  state_ = (std::rotl(state_, 23) ^ mix64(value)) * kAbsorbMultiplier;
  ++words_;
}

void CanonicalHasher::add_f64(double value) { add_u64(std::bit_cast<std::uint64_t>(value)); }

void CanonicalHasher::add_f32(float value) { add_u32(std::bit_cast<std::uint32_t>(value)); }

void CanonicalHasher::add_bytes(const void* bytes, std::size_t size) {
  add_u64(size);
  const auto* byte = static_cast<const unsigned char*>(bytes);
  std::size_t offset = 0;
  while (offset < size) {
    std::uint64_t word = 0;
    for (unsigned k = 0; k < 8 && offset < size; ++k, ++offset) {
      word |= static_cast<std::uint64_t>(byte[offset]) << (8 * k);
    }
    add_u64(word);
  }
}

std::uint64_t CanonicalHasher::digest() const { return mix64(state_ ^ mix64(words_)); }

void format_hash_hex(std::uint64_t hash, char (&out)[17]) {
  constexpr char kDigits[] = "0123456789abcdef";
  for (int k = 15; k >= 0; --k) {
    out[k] = kDigits[hash & 0xFu];
    hash >>= 4;
  }
  out[16] = '\0';
}

}  // namespace kernel
