// ARM semihosting calls (Cortex-M, `bkpt 0xAB`): the bare-metal backend's only way to talk to its host or QEMU.
#pragma once

#include <cstdint>

namespace hal::semihosting {

// Operation numbers from ARM's semihosting specification.
inline constexpr std::uint32_t kWrite0 = 0x04;          // write a NUL-terminated string to the debug console
inline constexpr std::uint32_t kClock = 0x10;           // centiseconds since the program started
inline constexpr std::uint32_t kExitExtended = 0x20;    // stop with a reason and an exit code
inline constexpr std::uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit

// Performs semihosting operation `operation` with argument block `argument`; returns the host's r0.
inline std::uint32_t call(std::uint32_t operation, const void* argument) {
  register std::uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace hal::semihosting
