// Entry point of the imin command-line tool.
#include <cstdio>
#include <exception>

#include "command_line.hpp"

int main(int argc, char** argv) {
  try {
    return imin_app::run_command_line(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "imin: error: %s\n", error.what());
    return 1;
  }
}
