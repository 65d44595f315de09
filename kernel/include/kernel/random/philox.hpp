// Philox4x32-10, the counter-based generator of Salmon, Moraes, Dror and Shaw, "Parallel Random Numbers: As Easy
// as 1, 2, 3" (SC'11), as specified by their Random123 library: a keyed bijection of a 128-bit counter.
#pragma once

#include <array>
#include <cstdint>

namespace kernel::random {

using PhiloxCounter = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

namespace philox_detail {

inline constexpr std::uint32_t kMultiplier0 = 0xD2511F53u;
inline constexpr std::uint32_t kMultiplier1 = 0xCD9E8D57u;
inline constexpr std::uint32_t kWeyl0 = 0x9E3779B9u;  // golden ratio
inline constexpr std::uint32_t kWeyl1 = 0xBB67AE85u;  // sqrt(3) - 1

// One Philox S-box round: two 32x32->64 multiplications, a swap and a key XOR.
constexpr PhiloxCounter round(const PhiloxCounter& x, const PhiloxKey& key) {
  const std::uint64_t product0 = static_cast<std::uint64_t>(kMultiplier0) * x[0];
  const std::uint64_t product1 = static_cast<std::uint64_t>(kMultiplier1) * x[2];
  const auto high0 = static_cast<std::uint32_t>(product0 >> 32);
  const auto low0 = static_cast<std::uint32_t>(product0);
  const auto high1 = static_cast<std::uint32_t>(product1 >> 32);
  const auto low1 = static_cast<std::uint32_t>(product1);
  return {high1 ^ x[1] ^ key[0], low1, high0 ^ x[3] ^ key[1], low0};
}

}  // namespace philox_detail

// Returns Philox4x32 with 10 rounds of `counter` under `key`: 128 uniformly distributed bits per counter value.
constexpr PhiloxCounter philox4x32_10(PhiloxCounter counter, PhiloxKey key) {
  counter = philox_detail::round(counter, key);
  for (int r = 1; r < 10; ++r) {
    key[0] += philox_detail::kWeyl0;
    key[1] += philox_detail::kWeyl1;
    counter = philox_detail::round(counter, key);
  }
  return counter;
}

}  // namespace kernel::random
