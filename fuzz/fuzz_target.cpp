// One libFuzzer target per reader: IMIN_FUZZ_READER (a name of reader_names()) is set by fuzz/CMakeLists.txt.
// A broken promise aborts, which libFuzzer reports as a finding and saves the input.
#include <cstdio>
#include <cstdlib>

#include "reader_probe.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const imin_fuzz::ProbeOutcome outcome = imin_fuzz::probe_reader(IMIN_FUZZ_READER, data, size);
  if (!outcome.violation.empty()) {
    std::fprintf(stderr, "%s: %s\n", IMIN_FUZZ_READER, outcome.violation.c_str());
    std::abort();
  }
  return 0;
}
