// RandomStream: a position in the Philox sequence keyed by (seed, stream); a small value that can be copied,
// hashed and stored in a State or checkpoint, and that names exactly which numbers it will produce next.
#pragma once

#include <cstdint>

#include "kernel/random/philox.hpp"

namespace kernel::random {

// Draw n (n = 0, 1, 2, ...) of stream (seed, stream) is half n % 2 of
// philox4x32_10({block_lo, block_hi, stream_lo, stream_hi}, {seed_lo, seed_hi}) with block = n / 2,
// the low 64-bit half being words 0 (low) and 1 (high). This mapping is frozen: recorded runs depend on it.
class RandomStream {
 public:
  // Positions the stream at draw `counter` of the sequence keyed by `seed` and `stream` (both any 64-bit value).
  constexpr RandomStream(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter = 0)
      : seed_(seed), stream_(stream), counter_(counter) {}

  // Returns the next 64 uniformly distributed bits and advances the counter by one.
  constexpr std::uint64_t next_u64() {
    const std::uint64_t block = counter_ >> 1;
    const PhiloxCounter words = philox4x32_10(
        {static_cast<std::uint32_t>(block), static_cast<std::uint32_t>(block >> 32),
         static_cast<std::uint32_t>(stream_), static_cast<std::uint32_t>(stream_ >> 32)},
        {static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32)});
    const unsigned half = static_cast<unsigned>(counter_ & 1u) * 2u;
    ++counter_;
    return static_cast<std::uint64_t>(words[half]) | (static_cast<std::uint64_t>(words[half + 1]) << 32);
  }

  // The seed (Philox key) this stream was made with.
  constexpr std::uint64_t seed() const { return seed_; }
  // The stream identifier (high half of the Philox counter).
  constexpr std::uint64_t stream() const { return stream_; }
  // How many 64-bit draws have been taken so far; restoring a stream needs (seed, stream, counter) only.
  constexpr std::uint64_t counter() const { return counter_; }

  friend constexpr bool operator==(const RandomStream&, const RandomStream&) = default;

 private:
  std::uint64_t seed_;
  std::uint64_t stream_;
  std::uint64_t counter_;
};

}  // namespace kernel::random
