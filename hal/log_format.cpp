// Platform-independent part of the log seam: level names and formatting into a fixed buffer.
#include <cstdio>

#include "hal/log.hpp"

namespace hal {

const char* log_level_name(LogLevel level) {
  switch (level) {
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warning: return "warning";
    case LogLevel::error: return "error";
  }
  return "unknown";
}

void log_vformat(LogLevel level, const char* format, va_list arguments) {
  char line[kLogLineBytes];
  // vsnprintf always terminates and reports truncation only by its return value, which a log can ignore.
  std::vsnprintf(line, sizeof line, format, arguments);
  log_write(level, line);
}

void log_format(LogLevel level, const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  log_vformat(level, format, arguments);
  va_end(arguments);
}

}  // namespace hal
