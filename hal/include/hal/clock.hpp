// The clock seam: a monotonic time source for progress reports and benchmarks, never for simulation results.
#pragma once

#include <cstdint>

namespace hal {

// Returns nanoseconds since an arbitrary fixed origin; never decreases; resolution depends on the platform.
std::uint64_t monotonic_ns();

}  // namespace hal
