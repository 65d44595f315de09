// Bare-metal backend of the log sink: semihosting SYS_WRITE0 of "imin [level] message\n".
#include "hal/log.hpp"
#include "semihosting.hpp"

namespace hal {

void log_write(LogLevel level, const char* message) {
  semihosting::call(semihosting::kWrite0, "imin [");
  semihosting::call(semihosting::kWrite0, log_level_name(level));
  semihosting::call(semihosting::kWrite0, "] ");
  semihosting::call(semihosting::kWrite0, message);
  semihosting::call(semihosting::kWrite0, "\n");
}

}  // namespace hal
