// The abort seam: a named, unrecoverable failure of an internal invariant (never used for bad user input).
#pragma once

namespace hal {

// Reports "imin: fatal: <file>:<line>: <message>" through the platform and stops the program; never returns.
[[noreturn]] void fatal(const char* file, int line, const char* message);

// Ends the program with `status` (0 success); on bare metal this is a semihosting exit.
[[noreturn]] void platform_exit(int status);

}  // namespace hal

// Checks an internal invariant in every build type (not only debug); the message must be a string literal.
#define IMIN_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0) : ::hal::fatal(__FILE__, __LINE__, "assertion failed: " #condition ": " message))
