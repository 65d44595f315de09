// Bare-metal backend of the abort seam: the message through semihosting, then a semihosting exit with status 1.
#include <cstddef>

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
  // Assembled by hand: the C library's snprintf would link a heap on newlib-nano.
  char text[256];
  std::size_t at = 0;
  auto put = [&](const char* part) {
    while (*part != '\0' && at + 1 < sizeof text) text[at++] = *part++;
  };
  char digits[12];
  int n = 0;
  unsigned magnitude = line < 0 ? 0u - static_cast<unsigned>(line) : static_cast<unsigned>(line);
  do {
    digits[n++] = static_cast<char>('0' + magnitude % 10);
    magnitude /= 10;
  } while (magnitude != 0);
  char number[13];
  int k = 0;
  if (line < 0) number[k++] = '-';
  while (n > 0) number[k++] = digits[--n];
  number[k] = '\0';
  put("imin: fatal: ");
  put(file);
  put(":");
  put(number);
  put(": ");
  put(message);
  put("\n");
  text[at] = '\0';
  semihosting::call(semihosting::kWrite0, text);
  platform_exit(1);
}

}  // namespace hal
