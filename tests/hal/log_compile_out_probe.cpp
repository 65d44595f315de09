// Probe for hal.log_messages_compile_out: compiled with IMIN_LOG_MIN_LEVEL=2, only the warning's text may remain.
#include "hal/log.hpp"

void log_compile_out_probe(int value) {
  IMIN_LOG_DEBUG("probe-debug-marker %d", value);
  IMIN_LOG_INFO("probe-info-marker %d", value);
  IMIN_LOG_WARNING("probe-warning-marker %d", value);
}
