// Running other programs from `imin experiment`: this program itself (each grid run is a `train` and an `eval`
// process, so runs share nothing) and gnuplot, with their output in files, and a pool of worker threads that keeps
// `jobs` of them going at once.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace imin_app {

// The path of the running program (/proc/self/exe resolved), to start it again.
std::string this_program();

// How a child process ended.
struct ChildOutcome {
  bool ok = false;       // exited with status 0
  std::string how;       // "exit status 1", "killed by signal 9", "cannot start: ..."
  double seconds = 0.0;  // wall time, s
};

// Runs `program` (a path, or a name looked up in PATH) with `args`, its standard output written to `stdout_path`
// and its standard error to `stderr_path` (created or truncated), in `working_directory` (empty: this process's),
// and waits for it. The child dies with this process, runs in a process group of its own and is passed the stop
// of a SIGINT or SIGTERM (interruption.hpp).
ChildOutcome run_child(const std::string& program, const std::vector<std::string>& args, const std::string& stdout_path,
                       const std::string& stderr_path, const std::string& working_directory = "");

// Calls `task(i)` for every i in [0, count) on `jobs` threads, each taking the next index when it is free, until a
// stop is asked for (interruption.hpp); an exception thrown by a task is caught and its message returned (one per
// failed index, in index order).
std::vector<std::string> run_pool(std::size_t count, int jobs, const std::function<void(std::size_t)>& task);

}  // namespace imin_app
