// Bare-metal backend of the abort seam: the message through semihosting, then a semihosting exit with status 1.
#include <cstdio>

#include "hal/fatal.hpp"
#include "semihosting.hpp"

namespace hal {

void platform_exit(int status) {
  const std::uint32_t block[2] = {semihosting::kApplicationExit, static_cast<std::uint32_t>(status)};
  semihosting::call(semihosting::kExitExtended, block);
  // A debugger that ignores the exit request must not let the program run on.
  for (;;) {
  }
}

void fatal(const char* file, int line, const char* message) {
  char text[256];
  std::snprintf(text, sizeof text, "imin: fatal: %s:%d: %s\n", file, line, message);
  semihosting::call(semihosting::kWrite0, text);
  platform_exit(1);
}

}  // namespace hal
