#include "io/interruption.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace imin_app {
namespace {

constexpr int kMaxChildren = 256;
std::atomic<int> g_signal{0};
std::atomic<pid_t> g_children[kMaxChildren];
std::atomic<bool> g_installed{false};

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<pid_t>::is_always_lock_free,
              "the handler reads these atomics: they must be lock-free to be async-signal-safe");

void say(const char* text) {
  // write(2) is async-signal-safe; a short write to the terminal is not worth retrying here.
  const ssize_t ignored = write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

void pass_on(int signal) {
  for (std::atomic<pid_t>& child : g_children) {
    const pid_t pid = child.load();
    if (pid > 0) kill(pid, signal);
  }
}

void on_signal(int signal) {
  int expected = 0;
  if (g_signal.compare_exchange_strong(expected, signal)) {
    say("\nimin: stopping after the step in progress (its checkpoint is written first); send the signal again to "
        "stop at once\n");
    pass_on(SIGTERM);
    return;
  }
  say("\nimin: stopped at once; the last checkpoint on disk is complete\n");
  pass_on(SIGKILL);
  _exit(128 + signal);
}

}  // namespace

void install_interruption_handlers() {
  if (g_installed.exchange(true)) return;
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interruption_signal() { return g_signal.load(); }

void register_child(pid_t pid) {
  for (std::atomic<pid_t>& child : g_children) {
    pid_t empty = 0;
    if (child.compare_exchange_strong(empty, pid)) {
      // A stop asked for just before the child was registered still reaches it.
      if (g_signal.load() != 0) kill(pid, SIGTERM);
      return;
    }
  }
}

void unregister_child(pid_t pid) {
  for (std::atomic<pid_t>& child : g_children) {
    pid_t mine = pid;
    if (child.compare_exchange_strong(mine, 0)) return;
  }
}

void stop_if_interrupted(const std::string& kept) {
  if (const int signal = g_signal.load(); signal != 0) throw Interrupted(signal, kept);
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace imin_app
