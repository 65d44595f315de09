// Entry point of the imin command-line tool.
#include <cstdio>
#include <exception>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "command_line.hpp"

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // The learner's batch matrices (tens of MB on Hangzhou) are allocated and freed many times an iteration; served
  // by mmap (glibc's choice for large blocks), each is a fresh mapping whose pages fault in zeroed. From the heap,
  // kept there after free, they reuse their pages. Only where memory comes from changes, never a value.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  try {
    return imin_app::run_command_line(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "imin: error: %s\n", error.what());
    return 1;
  }
}
