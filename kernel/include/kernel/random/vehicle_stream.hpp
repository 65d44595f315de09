// vehicle_stream: the random numbers of one vehicle for one purpose at one step, as a RandomStream positioned
// from those three facts alone, so that no random state needs to live in the State and any thread order draws the
// same numbers. Stream id = (purpose << 32) | spawn ordinal; first draw = tick * kDrawsPerTick.
#pragma once

#include <cstdint>

#include "kernel/random/random_stream.hpp"

namespace kernel::random {

// What a run-phase draw is for; the values are frozen (recorded runs depend on them).
enum class VehiclePurpose : std::uint32_t { krauss_dawdle = 1, idm_noise = 2, policy_sample = 3, camera_rate = 4 };

// Draws one vehicle may take for one purpose in one step (Beta samples by rejection use a handful).
inline constexpr std::uint64_t kDrawsPerTick = 256;

// The stream of `purpose` for spawn `ordinal` at step `tick` of a run seeded with `seed`.
constexpr RandomStream vehicle_stream(std::uint64_t seed, VehiclePurpose purpose, std::uint32_t ordinal,
                                      std::int64_t tick) {
  return RandomStream(seed, (static_cast<std::uint64_t>(purpose) << 32) | ordinal,
                      static_cast<std::uint64_t>(tick) * kDrawsPerTick);
}

}  // namespace kernel::random
