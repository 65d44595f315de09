// SimulationOutputs: the files `imin simulate` writes as the run goes (dense.csv, sparse.csv, run.log; which of
// them `--outputs` says), each streamed to a temporary and published at the end (StreamedFile). The rows are
// formatted and written either on the stepping thread or on a writer thread of their own, a few steps behind:
// the bytes are the same either way (one writer, steps in order), and memory stays bounded (at most kDepth steps
// of points wait). A run that ends with an error or an interruption drops them all: nothing appears.
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/observation.hpp"
#include "kernel/state.hpp"
#include "kernel/state_hash.hpp"
#include "run_log.hpp"
#include "streamed_file.hpp"
#include "trajectory_row_formatter.hpp"

namespace imin_app {

// The outputs `--outputs` asks for.
struct OutputSelection {
  bool dense = false;
  bool sparse = false;
  bool summary = false;
  bool log = false;
};

// Parses `--outputs`: a comma-separated list of dense, sparse, summary, log; throws the one-line reason.
OutputSelection parse_outputs(const std::string& list);

class SimulationOutputs {
 public:
  // Opens the temporaries of the selected files in `folder` and writes their headers (`header` for run.log);
  // with `writer_thread`, starts the thread that formats and writes.
  SimulationOutputs(const kernel::Model& model, const std::string& folder, const OutputSelection& selection,
                    const RunLog& header, bool writer_thread);
  // Stops the writer thread, if any, without waiting for its work; unpublished files are removed.
  ~SimulationOutputs();
  SimulationOutputs(const SimulationOutputs&) = delete;
  SimulationOutputs& operator=(const SimulationOutputs&) = delete;

  // Whether the steps' points are needed, and all of them (dense) or only the sighted ones.
  bool wants_points() const { return dense_.has_value() || sparse_.has_value(); }
  bool wants_every_point() const { return dense_.has_value(); }

  // Takes the points of step `step` (1-based; swapped out of `points`, which comes back empty with some capacity)
  // and `state`, the state after the step (digested here for run.log). Rethrows a write error of the writer.
  void add_step(std::size_t step, std::vector<kernel::DensePoint>& points, const kernel::State& state);

  // Waits for the writer, then publishes the files (dense.csv, sparse.csv, run.log), saying so on stdout.
  void commit(const std::string& folder);

  // How many steps of points may wait for the writer thread.
  static constexpr std::size_t kDepth = 4;

 private:
  struct StepRecord {
    std::size_t step = 0;
    std::vector<kernel::DensePoint> points;
    kernel::StateDigest digest;
  };

  void write(const StepRecord& record);  // formats and writes one step (on one thread only)
  void run_writer();
  void stop_writer(bool finish_the_work);

  TrajectoryRowFormatter formatter_;
  kernel::StateDigester digester_;
  std::optional<StreamedFile> dense_, sparse_, log_;
  std::size_t dense_rows_ = 0;
  std::size_t sparse_rows_ = 0;
  std::size_t log_steps_ = 0;

  // The writer thread's queue: a ring of kDepth records, [head_, head_ + count_) waiting.
  StepRecord direct_;  // the record of a run without a writer thread
  std::array<StepRecord, kDepth> ring_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  bool finishing_ = false;  // no more records: write the rest and stop
  bool abandoning_ = false; // stop now
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread writer_;
};

}  // namespace imin_app
