#include "experiment/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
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

extern char** environ;

namespace imin_app::experiment {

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
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (!working_directory.empty()) posix_spawn_file_actions_addchdir_np(&files, working_directory.c_str());
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = program.find('/') == std::string::npos
                          ? posix_spawnp(&pid, program.c_str(), &files, nullptr, argv.data(), environ)
                          : posix_spawn(&pid, program.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) {
    outcome.how = "cannot start " + program + ": " + std::strerror(spawned);
    return outcome;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      outcome.how = std::string("cannot wait for ") + program + ": " + std::strerror(errno);
      return outcome;
    }
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) {
    outcome.ok = WEXITSTATUS(status) == 0;
    // posix_spawnp reports a program missing from PATH as the child's exit status 127.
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
    for (std::size_t i = next++; i < count; i = next++) {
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

}  // namespace imin_app::experiment
