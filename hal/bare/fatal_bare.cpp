// Bare-metal backend of the abort seam: the message through semihosting, then a semihosting exit with status 1.
#include "hal/fatal.hpp"
#include "hal/text_writer.hpp"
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
  // Assembled without snprintf, which would link a heap on newlib-nano.
  char text[256];
  TextWriter(text, sizeof text).text("imin: fatal: ").text(file).text(":").decimal(line).text(": ").text(message)
      .text("\n");
  semihosting::call(semihosting::kWrite0, text);
  platform_exit(1);
}

}  // namespace hal
