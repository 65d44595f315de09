// run.log: the record of a simulation run that `imin replay` checks against. A text file of "key value" lines:
// the format tag, the version, the RunSpec fields, one `input <hash> <path>` per file read, then one line per step
// `step <k> <state hash> <field hashes...>` (after step k, field order of kernel::StateField), then `end`.
#pragma once

#include <string>
#include <vector>

#include "formats/run_spec.hpp"
#include "kernel/expected.hpp"
#include "kernel/state_hash.hpp"

namespace imin_app {

// The content of a run.log.
struct RunLog {
  RunSpec spec;
  std::string version;
  std::vector<std::pair<std::string, std::uint64_t>> inputs;  // (path, hash)
  std::vector<kernel::StateDigest> steps;                     // steps[k - 1]: after step k
};

// A hash as run.log and summary.json write it: 16 lower-case hex digits.
std::string hex(std::uint64_t value);

// The text of `log`.
std::string format_run_log(const RunLog& log);

// The pieces of that text, for writing it as a run goes: the lines before the steps (`log.steps` is not read),
// one step's line, and the last line.
std::string format_run_log_header(const RunLog& log);
inline constexpr std::size_t kRunLogStepMaxBytes = 5 + 20 + 17 * (kernel::kStateFieldCount + 1) + 1;
// Writes the line of step `step` (1-based) with `digest` at `out` (kRunLogStepMaxBytes of room); returns its end.
char* write_run_log_step(std::size_t step, const kernel::StateDigest& digest, char* out);
inline constexpr const char* kRunLogEnd = "end\n";

// Parses the run.log text read from `path`; the error names the path, the line and what was expected there.
kernel::Expected<RunLog> parse_run_log(const std::string& text, const std::string& path);

}  // namespace imin_app
