// The progress line of a long command (train): rewritten in place on a terminal, one plain line each otherwise
// (a log file, a pipe).
#pragma once

#include <string>

namespace imin_app {

// Shows `line` on stderr; `last` ends it (on a terminal the next line starts below it).
void show_progress(const std::string& line, bool last);

}  // namespace imin_app
