// SIGINT and SIGTERM for the long commands (train, experiment): the first asks the work to stop at its next safe
// point (the checkpoint of the iteration in progress is written first) and is passed on to the child processes
// registered here as SIGTERM; a second stops at once (children get SIGKILL), which loses only the iteration in
// progress, since every checkpoint on disk is complete.
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>

namespace imin_app {

// Installs the handlers of SIGINT and SIGTERM for this process (idempotent).
void install_interruption_handlers();

// The signal that asked this process to stop (SIGINT or SIGTERM), or 0.
int interruption_signal();

// Children to pass a stop on to: registered while they run (at most 256 at once; more are not passed on).
void register_child(pid_t pid);
void unregister_child(pid_t pid);

// Thrown at a safe point after a stop was asked for; `what()` says what is kept. main exits with 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  // The signal that asked for the stop.
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted with `kept` (what the rerun continues from) when a stop was asked for.
void stop_if_interrupted(const std::string& kept);

// The signal's name: "SIGINT", "SIGTERM" or "signal N".
std::string signal_name(int signal);

}  // namespace imin_app
