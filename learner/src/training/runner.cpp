#include "learner/training/runner.hpp"

#include <cstdio>

#include "hal/clock.hpp"
#include "hal/file.hpp"

namespace learner {
namespace {

kernel::Expected<void> write_log(const std::string& path, const TrainLog& log) {
  const std::string text = format_train_log(log);
  const hal::FileResult written = hal::write_file_atomically(path.c_str(), text.data(), text.size());
  if (!written.ok) return kernel::Error{path + ": cannot write: " + written.reason};
  return {};
}

// The log of an earlier run at `path`, or none when it is missing or unreadable.
bool earlier_log(const std::string& path, TrainLog* log) {
  std::size_t size = 0;
  if (!hal::file_size(path.c_str(), &size).ok) return false;
  std::string text(size, '\0');
  if (!hal::read_file(path.c_str(), text.data(), size).ok) return false;
  kernel::Expected<TrainLog> parsed = parse_train_log(text, path);
  if (!parsed.ok()) return false;
  *log = std::move(parsed).value();
  return true;
}

bool exists(const std::string& path) {
  std::size_t size = 0;
  return hal::file_size(path.c_str(), &size).ok;
}

// Whether to continue, saying why on `hooks.note` when the choice was automatic.
bool continues(Resume resume, const TrainLog& header, const std::string& checkpoint_path, const std::string& log_path,
               const RunnerHooks& hooks) {
  if (resume == Resume::always) return true;
  if (resume == Resume::never || !exists(checkpoint_path)) return false;
  TrainLog previous;
  if (earlier_log(log_path, &previous) && same_training(previous, header)) {
    hooks.note("imin train: continuing from " + checkpoint_path + ", left by the same command (--fresh starts over)");
    return true;
  }
  hooks.note("imin train: " + checkpoint_path + " was left by a different command (see " + log_path +
             "); starting over");
  return false;
}

// Restores `method` from the checkpoint at `path`, checking that it is `kind`'s, of `seed` and not diverged.
kernel::Expected<void> restore_from(Method& method, const MethodKind& kind, std::uint64_t seed,
                                    const std::string& path) {
  kernel::Expected<Checkpoint> loaded = load_checkpoint(path);
  if (!loaded.ok()) return loaded.error();
  const Checkpoint& c = loaded.value();
  if (c.method != kind.name) {
    return kernel::Error{path + ": the checkpoint is from " + c.method + " training, not " + kind.name};
  }
  if (c.seed != seed) {
    return kernel::Error{path + ": the checkpoint was made with seed " + std::to_string(c.seed) + "; expected " +
                         std::to_string(seed)};
  }
  if (kernel::Expected<void> restored = method.restore(c); !restored.ok()) return restored.error().within(path);
  if (!method.finite()) {
    return kernel::Error{path +
                         ": the policy's weights are not all finite; expected a checkpoint of a training that "
                         "had not diverged (--fresh starts over)"};
  }
  return {};
}

}  // namespace

std::string figures_text(const std::vector<Figure>& figures) {
  std::string text;
  char value[64];
  for (const Figure& f : figures) {
    std::snprintf(value, sizeof value, "%.*f", f.decimals, f.value);
    text += "  " + f.name + " " + value;
  }
  return text;
}

std::string progress_line(const std::string& unit, const IterationReport& report, std::uint64_t planned,
                          double elapsed_s, std::uint64_t done_here, std::uint64_t left) {
  std::string line =
      unit + " " + std::to_string(report.iteration) + "/" + std::to_string(planned) + figures_text(report.figures);
  char value[64];
  const double eta = done_here > 0 ? elapsed_s / static_cast<double>(done_here) * static_cast<double>(left) : 0.0;
  std::snprintf(value, sizeof value, "  %.0f s, ETA %.0f s", elapsed_s, eta);
  return line + value;
}

kernel::Expected<TrainingOutcome> run_training(Method& method, const MethodKind& kind, std::uint64_t seed,
                                               const TrainLog& header, const std::string& checkpoint_path,
                                               const std::string& log_path, Resume resume, const RunnerHooks& hooks) {
  TrainingOutcome outcome;
  TrainLog log = header;
  log.unit = kind.unit;
  for (const auto& [key, value] : method.facts()) log.facts.emplace_back(key, value);
  if (continues(resume, header, checkpoint_path, log_path, hooks)) {
    if (kernel::Expected<void> restored = restore_from(method, kind, seed, checkpoint_path); !restored.ok()) {
      return restored.error();
    }
    outcome.resumed = true;
    // The earlier records up to the checkpoint's iteration are kept (a log may hold one more: it is written first).
    TrainLog previous;
    if (earlier_log(log_path, &previous) && previous.unit == log.unit) {
      log.resumed_after = previous.resumed_after;
      for (const TrainLogRecord& r : previous.records) {
        if (r.iteration <= method.iterations_done()) log.records.push_back(r);
      }
    }
    log.resumed_after.push_back(method.iterations_done());
  }
  outcome.done = method.iterations_done();
  if (hooks.stop_requested()) {
    outcome.stopped = true;
    return outcome;
  }
  const std::uint64_t start = hal::monotonic_ns();
  const std::uint64_t first = method.iterations_done();
  while (!method.finished()) {
    IterationReport report = method.iterate();
    if (!method.finite()) {
      return kernel::Error{"training diverged at " + kind.unit + " " + std::to_string(report.iteration) +
                           ": the policy's weights are no longer finite; " + checkpoint_path + " keeps " + kind.unit +
                           " " + std::to_string(report.iteration - 1)};
    }
    for (Figure& f : hooks.measure(method, report.iteration)) report.figures.push_back(std::move(f));
    log.records.push_back(record_of(report));
    if (kernel::Expected<void> written = write_log(log_path, log); !written.ok()) return written.error();
    Checkpoint c = method.checkpoint();
    c.method = kind.name;
    c.seed = seed;
    if (kernel::Expected<void> saved = save_checkpoint(checkpoint_path, c); !saved.ok()) return saved.error();
    outcome.done = method.iterations_done();
    const std::uint64_t planned = method.planned_iterations();
    const double elapsed = static_cast<double>(hal::monotonic_ns() - start) * 1e-9;
    hooks.show(progress_line(kind.unit, report, planned, elapsed, outcome.done - first,
                             planned > outcome.done ? planned - outcome.done : 0),
               method.finished());
    if (!method.finished() && hooks.stop_requested()) {
      outcome.stopped = true;
      return outcome;
    }
  }
  for (const Figure& f : method.result().summary) log.result.emplace_back(f.name, f.value);
  if (kernel::Expected<void> written = write_log(log_path, log); !written.ok()) return written.error();
  return outcome;
}

}  // namespace learner
