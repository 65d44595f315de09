#include "io/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "io/interruption.hpp"

namespace imin_app {

std::string this_program() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("imin") : self.string();
}

ChildOutcome run_child(const std::string& program, const std::vector<std::string>& args, const std::string& stdout_path,
                       const std::string& stderr_path, const std::string& working_directory) {
  ChildOutcome outcome;
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // The child's files are opened here, so that a failure is reported as what it is.
  const int out = open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = out < 0 ? -1
                  : stderr_path == stdout_path
                      ? fcntl(out, F_DUPFD_CLOEXEC, 0)  // one file, one offset
                      : open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0 || err < 0) {
    outcome.how = "cannot open " + (out < 0 ? stdout_path : stderr_path) + ": " + std::strerror(errno);
    if (out >= 0) close(out);
    return outcome;
  }
  const pid_t parent = getpid();
  const auto start = std::chrono::steady_clock::now();
  // fork + exec rather than posix_spawn, for what the child must do before exec: die with this process (a
  // SIGKILLed experiment leaves no run going, as after a power cut), and sit in a process group of its own, so a
  // Ctrl-C on the terminal reaches only this process, which passes one SIGTERM on (interruption.hpp). Between fork
  // and exec only async-signal-safe calls are made.
  const pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (dup2(out, STDOUT_FILENO) < 0 || dup2(err, STDERR_FILENO) < 0) _exit(126);
    if (!working_directory.empty() && chdir(working_directory.c_str()) != 0) {
      const char message[] = "imin experiment: cannot enter the experiment's folder\n";
      const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
      (void)ignored;
      _exit(126);
    }
    if (program.find('/') == std::string::npos) {
      execvp(program.c_str(), argv.data());
    } else {
      execv(program.c_str(), argv.data());
    }
    _exit(127);
  }
  close(out);
  close(err);
  if (pid < 0) {
    outcome.how = "cannot start " + program + ": " + std::strerror(errno);
    return outcome;
  }
  register_child(pid);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      unregister_child(pid);
      outcome.how = std::string("cannot wait for ") + program + ": " + std::strerror(errno);
      return outcome;
    }
  }
  unregister_child(pid);
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) {
    outcome.ok = WEXITSTATUS(status) == 0;
    // A program that cannot be executed (missing from PATH, say) is the child's exit status 127.
    outcome.how = WEXITSTATUS(status) == 127 ? "cannot start " + program + " (not found)"
                                             : "exit status " + std::to_string(WEXITSTATUS(status));
  } else if (WIFSIGNALED(status)) {
    outcome.how = "killed by signal " + std::to_string(WTERMSIG(status));
  } else {
    outcome.how = "ended abnormally";
  }
  return outcome;
}

std::vector<std::string> run_pool(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::mutex failures_mutex;
  std::map<std::size_t, std::string> failures;
  const auto worker = [&] {
    // After a stop was asked for, no new task starts; the running ones end at their next safe point.
    for (std::size_t i = next++; i < count && interruption_signal() == 0; i = next++) {
      try {
        task(i);
      } catch (const std::exception& error) {
        const std::lock_guard<std::mutex> lock(failures_mutex);
        failures[i] = error.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int k = 1; k < std::max(1, jobs); ++k) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  std::vector<std::string> out;
  for (auto& [i, message] : failures) out.push_back(std::move(message));
  return out;
}

}  // namespace imin_app
