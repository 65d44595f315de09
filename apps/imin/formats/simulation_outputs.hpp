// SimulationOutputs: the files `imin simulate` writes as the run goes (dense.csv, sparse.csv, run.log; which of
// them `--outputs` says), each streamed to a temporary and published at the end (StreamedFile). The steps' points
// gather in batches of up to kBatchSteps steps (or kBatchRows rows); a batch is formatted and written either on
// the stepping thread or by a writer thread of its own, while the next batches gather. When the writer falls
// behind, the stepping thread formats a batch itself instead of waiting and hands over its text. The bytes are the
// same either way: a row's text does not depend on who formats it, and the writer writes the batches in order.
// Memory stays bounded: kDepth batches at most. A run that ends with an error or an interruption drops every
// file: nothing appears.
#pragma once

#include <algorithm>
#include <array>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "formats/run_log.hpp"
#include "formats/trajectory_row_formatter.hpp"
#include "io/streamed_file.hpp"
#include "kernel/model.hpp"
#include "kernel/observation.hpp"
#include "kernel/state.hpp"
#include "kernel/state_hash.hpp"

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
  // Who formats the rows, with a writer thread: the writer, and the stepping thread when the writer is behind (the
  // default); or the stepping thread always (for the tests that check both hand-overs write the same bytes).
  enum class Formatting : std::uint8_t { writer_unless_behind, stepping_thread };

  // Opens the temporaries of the selected files in `folder` and writes their headers (`header` for run.log);
  // with `writer_thread`, starts the thread that formats and writes.
  SimulationOutputs(const kernel::Model& model, const std::string& folder, const OutputSelection& selection,
                    const RunLog& header, bool writer_thread, Formatting formatting = Formatting::writer_unless_behind);
  // Stops the writer thread, if any, without waiting for its work; unpublished files are removed.
  ~SimulationOutputs();
  SimulationOutputs(const SimulationOutputs&) = delete;
  SimulationOutputs& operator=(const SimulationOutputs&) = delete;

  // Whether the steps' points are needed, and all of them (dense) or only the sighted ones.
  bool wants_points() const { return dense_.has_value() || sparse_.has_value(); }
  bool wants_every_point() const { return dense_.has_value(); }

  // Where the next step's points go (appended by the caller's sink); valid until the next end_step().
  std::vector<kernel::DensePoint>& step_points() { return open_->points; }

  // Ends step `step` (1-based), whose points are in step_points() and after which the run is in `state` (digested
  // here for run.log). Rethrows a write error of the writer.
  void end_step(std::size_t step, const kernel::State& state);

  // Writes what is left, waits for the writer, then publishes the files (dense.csv, sparse.csv, run.log), saying
  // so on stdout.
  void commit(const std::string& folder);

  // Batches that may wait for the writer thread, and the size of a batch.
  static constexpr std::size_t kDepth = 4;
  static constexpr std::size_t kBatchSteps = 16;
  static constexpr std::size_t kBatchRows = 8192;

 private:
  // Text formatted ahead of the writer: a buffer that grows to the largest batch and is reused.
  struct TextBuffer {
    std::vector<char> bytes;
    std::size_t used = 0;
    char* reserve(std::size_t n) {
      if (bytes.size() - used < n) bytes.resize(used + n);
      return bytes.data() + used;
    }
    void advance(std::size_t n) { used += n; }
    void append(std::string_view text) {
      std::copy(text.begin(), text.end(), reserve(text.size()));
      used += text.size();
    }
  };

  // Consecutive steps: their points and, for run.log, the digest after each.
  struct Batch {
    std::vector<kernel::DensePoint> points;  // to format, unless `formatted`
    std::array<std::size_t, kBatchSteps> step{};
    std::array<kernel::StateDigest, kBatchSteps> digest{};
    std::size_t steps = 0;
    bool formatted = false;  // the stepping thread formatted the rows into the texts
    TextBuffer dense_text, sparse_text;
    std::size_t dense_rows = 0, sparse_rows = 0;
  };

  // Formats `points`' rows with `formatter` into `dense` and `sparse` (either may be null), counting them.
  template <class Out>
  static void format_rows(TrajectoryRowFormatter& formatter, const std::vector<kernel::DensePoint>& points, Out* dense,
                          Out* sparse, std::size_t& dense_rows, std::size_t& sparse_rows);
  void write(Batch& batch);  // writes one batch (on one thread at a time) and empties it
  void publish();            // hands the open batch to the writer (or writes it) and opens the next
  void run_writer();
  void stop_writer(bool finish_the_work);

  TrajectoryRowFormatter formatter_;           // the writer's
  TrajectoryRowFormatter stepping_formatter_;  // the stepping thread's, when it formats ahead
  kernel::StateDigester digester_;
  std::optional<StreamedFile> dense_, sparse_, log_;
  Formatting formatting_;
  std::size_t dense_rows_ = 0;
  std::size_t sparse_rows_ = 0;
  std::size_t log_steps_ = 0;

  // The ring of batches: [head_, head_ + count_) wait for the writer, open_ gathers (outside that range).
  std::array<Batch, kDepth + 1> ring_;
  Batch* open_ = &ring_[0];
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  bool finishing_ = false;   // no more batches: write the rest and stop
  bool abandoning_ = false;  // stop now
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread writer_;
};

// The sink that hands a step's points to `outputs`' current batch: points on lane links are not written, as in
// the paper's data, and without dense.csv only the sighted ones are kept.
class OutputPoints final : public kernel::ObservationSink {
 public:
  OutputPoints(const kernel::Model& model, SimulationOutputs& outputs)
      : model_(model), outputs_(outputs), every_point_(outputs.wants_every_point()) {}
  void on_point(const kernel::DensePoint& point) override {
    if (model_.is_link(point.drivable) || !(every_point_ || point.sighted)) return;
    std::vector<kernel::DensePoint>& points = outputs_.step_points();
    points.push_back(point);
    points.back().features = nullptr;  // valid only during on_point
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}

 private:
  const kernel::Model& model_;
  SimulationOutputs& outputs_;
  bool every_point_;
};

}  // namespace imin_app
