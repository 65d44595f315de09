// Bare-metal backend of the clock: semihosting SYS_CLOCK (10 ms resolution; host time, so not a cycle count).
#include "hal/clock.hpp"
#include "semihosting.hpp"

namespace hal {

std::uint64_t monotonic_ns() {
  const std::uint32_t centiseconds = semihosting::call(semihosting::kClock, nullptr);
  return static_cast<std::uint64_t>(centiseconds) * 10'000'000u;
}

}  // namespace hal
