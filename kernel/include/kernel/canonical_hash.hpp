// CanonicalHasher: a 64-bit hash of a sequence of values, defined on their numeric values rather than on memory,
// so it is the same on every platform and endianness. Used for state hashes, input hashes and weight hashes.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace kernel {

// Every add_* call absorbs exactly one 64-bit word (integers zero- or sign-extended, floats as their IEEE-754
// bit pattern, so -0.0 and 0.0 differ and NaN payloads count); add_bytes absorbs its length and then its bytes
// packed little-endian eight to a word. Word absorption is a bijection of the running state, so any single changed
// word always changes the state, and the order of words matters. The function is frozen: changing it invalidates
// every recorded run.log and golden hash.
class CanonicalHasher {
 public:
  // Absorbs an unsigned 64-bit value (inline: a run.log hashes every step's state, word by word).
  void add_u64(std::uint64_t value) {
    state_ = (std::rotl(state_, 23) ^ mix64(value)) * kAbsorbMultiplier;
    ++words_;
  }
  // Absorbs a signed 64-bit value (two's complement).
  void add_i64(std::int64_t value) { add_u64(static_cast<std::uint64_t>(value)); }
  // Absorbs an unsigned 32-bit value, zero-extended.
  void add_u32(std::uint32_t value) { add_u64(value); }
  // Absorbs a signed 32-bit value, sign-extended.
  void add_i32(std::int32_t value) { add_i64(value); }
  // Absorbs the IEEE-754 binary64 bit pattern of `value`.
  void add_f64(double value) { add_u64(std::bit_cast<std::uint64_t>(value)); }
  // Absorbs the IEEE-754 binary32 bit pattern of `value`, zero-extended.
  void add_f32(float value);
  // Absorbs `size` bytes at `bytes` (which may be null when size is 0), preceded by the size.
  void add_bytes(const void* bytes, std::size_t size);

  // Returns the hash of everything absorbed so far (the number of words is folded in); does not change the hasher.
  std::uint64_t digest() const;

  // How many 64-bit words have been absorbed.
  std::uint64_t word_count() const { return words_; }

 private:
  // SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijective avalanche of one word.
  static constexpr std::uint64_t mix64(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9u;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBu;
    x ^= x >> 31;
    return x;
  }
  static constexpr std::uint64_t kAbsorbMultiplier = 0x9E3779B97F4A7C15u;  // odd: multiplication is a bijection

  std::uint64_t state_ = 0x6A09E667F3BCC908u;  // first 64 bits of frac(sqrt(2)), a nothing-up-my-sleeve start
  std::uint64_t words_ = 0;
};

// Formats `hash` as exactly 16 lower-case hexadecimal digits into `out` (17 bytes with the terminating NUL).
void format_hash_hex(std::uint64_t hash, char (&out)[17]);

}  // namespace kernel
