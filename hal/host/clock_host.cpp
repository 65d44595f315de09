// Host backend of the clock: POSIX CLOCK_MONOTONIC.
#include <time.h>

#include "hal/clock.hpp"

namespace hal {

std::uint64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1'000'000'000u + static_cast<std::uint64_t>(now.tv_nsec);
}

}  // namespace hal
