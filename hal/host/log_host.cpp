// Host backend of the log sink: one line per message on standard error.
#include <cstdio>

#include "hal/log.hpp"

namespace hal {

void log_write(LogLevel level, const char* message) {
  std::fprintf(stderr, "imin [%s] %s\n", log_level_name(level), message);
}

}  // namespace hal
