#include "io/progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace imin_app {

void show_progress(const std::string& line, bool last) {
  if (isatty(2) != 0) {
    std::fprintf(stderr, "\r%-110s%s", line.c_str(), last ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

}  // namespace imin_app
