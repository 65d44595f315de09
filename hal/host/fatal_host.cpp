// Host backend of the abort seam: message on standard error, then abort() so a debugger or core dump sees the site.
#include <cstdio>
#include <cstdlib>

#include "hal/fatal.hpp"

namespace hal {

void fatal(const char* file, int line, const char* message) {
  std::fprintf(stderr, "imin: fatal: %s:%d: %s\n", file, line, message);
  std::fflush(stderr);
  std::abort();
}

void platform_exit(int status) { std::exit(status); }

}  // namespace hal
