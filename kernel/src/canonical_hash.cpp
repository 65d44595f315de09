// CanonicalHasher: word absorption by rotate-xor-multiply over a SplitMix64-finalised word.
#include "kernel/canonical_hash.hpp"

namespace kernel {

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
