#include "formats/simulation_outputs.hpp"

#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "formats/trajectory_csv.hpp"

namespace imin_app {

OutputSelection parse_outputs(const std::string& list) {
  OutputSelection selection;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (name == "dense")
      selection.dense = true;
    else if (name == "sparse")
      selection.sparse = true;
    else if (name == "summary")
      selection.summary = true;
    else if (name == "log")
      selection.log = true;
    else
      throw std::runtime_error("--outputs: `" + name +
                               "` is not an output; expected a list of dense, sparse, summary, log");
    start = comma + 1;
  }
  return selection;
}

SimulationOutputs::SimulationOutputs(const kernel::Model& model, const std::string& folder,
                                     const OutputSelection& selection, const RunLog& header, bool writer_thread,
                                     Formatting formatting)
    : formatter_(model), stepping_formatter_(model), digester_(model.spawns.size()), formatting_(formatting) {
  if (selection.dense) dense_.emplace(folder + "/dense.csv");
  if (selection.sparse) sparse_.emplace(folder + "/sparse.csv");
  if (selection.log) log_.emplace(folder + "/run.log");
  const std::string csv_header = std::string(kTrajectoryHeader) + "\n";
  if (dense_) dense_->append(csv_header);
  if (sparse_) sparse_->append(csv_header);
  if (log_) log_->append(format_run_log_header(header));
  if (writer_thread && (dense_ || sparse_ || log_)) writer_ = std::thread([this] { run_writer(); });
}

SimulationOutputs::~SimulationOutputs() { stop_writer(false); }

template <class Out>
void SimulationOutputs::format_rows(TrajectoryRowFormatter& formatter, const std::vector<kernel::DensePoint>& points,
                                    Out* dense, Out* sparse, std::size_t& dense_rows, std::size_t& sparse_rows) {
  const std::size_t room = formatter.max_row_bytes();
  for (const kernel::DensePoint& point : points) {
    if (dense != nullptr) {
      char* row = dense->reserve(room);
      const std::size_t length = static_cast<std::size_t>(formatter.format(point, row) - row);
      dense->advance(length);
      ++dense_rows;
      if (sparse != nullptr && point.sighted) {
        sparse->append(std::string_view(row, length));
        ++sparse_rows;
      }
    } else if (sparse != nullptr && point.sighted) {
      char* row = sparse->reserve(room);
      sparse->advance(static_cast<std::size_t>(formatter.format(point, row) - row));
      ++sparse_rows;
    }
  }
}

void SimulationOutputs::write(Batch& batch) {
  if (batch.formatted) {
    if (dense_) dense_->append(std::string_view(batch.dense_text.bytes.data(), batch.dense_text.used));
    if (sparse_) sparse_->append(std::string_view(batch.sparse_text.bytes.data(), batch.sparse_text.used));
    dense_rows_ += batch.dense_rows;
    sparse_rows_ += batch.sparse_rows;
  } else {
    format_rows(formatter_, batch.points, dense_ ? &*dense_ : nullptr, sparse_ ? &*sparse_ : nullptr, dense_rows_,
                sparse_rows_);
  }
  if (log_) {
    for (std::size_t k = 0; k < batch.steps; ++k) {
      char* line = log_->reserve(kRunLogStepMaxBytes);
      log_->advance(static_cast<std::size_t>(write_run_log_step(batch.step[k], batch.digest[k], line) - line));
      ++log_steps_;
    }
  }
  batch.points.clear();
  batch.steps = 0;
  batch.formatted = false;
}

void SimulationOutputs::run_writer() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return count_ > 0 || finishing_ || abandoning_; });
    if (abandoning_ || (count_ == 0 && finishing_)) return;
    Batch& batch = ring_[head_];
    lock.unlock();
    try {
      write(batch);
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    lock.lock();
    head_ = (head_ + 1) % ring_.size();
    --count_;
    changed_.notify_all();
  }
}

void SimulationOutputs::end_step(std::size_t step, const kernel::State& state) {
  Batch& batch = *open_;
  batch.step[batch.steps] = step;
  if (log_) batch.digest[batch.steps] = digester_.digest(state);
  ++batch.steps;
  if (batch.steps == kBatchSteps || batch.points.size() >= kBatchRows) publish();
}

void SimulationOutputs::publish() {
  Batch& batch = *open_;
  if (batch.steps == 0) return;
  if (!writer_.joinable()) {
    write(batch);
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  // With the writer behind (every slot but the open one full), this thread formats the batch itself rather than
  // wait, and waits only for a slot to hand it over.
  if (count_ + 1 >= kDepth || formatting_ == Formatting::stepping_thread) {
    lock.unlock();
    batch.dense_text.used = batch.sparse_text.used = 0;
    batch.dense_rows = batch.sparse_rows = 0;
    format_rows(stepping_formatter_, batch.points, dense_ ? &batch.dense_text : nullptr,
                sparse_ ? &batch.sparse_text : nullptr, batch.dense_rows, batch.sparse_rows);
    batch.points.clear();
    batch.formatted = true;
    lock.lock();
  }
  changed_.wait(lock, [this] { return count_ < kDepth || error_; });
  if (error_) std::rethrow_exception(error_);
  // The open batch is the slot just after the waiting ones: publishing it extends their range by one, and the
  // next slot, free since count_ < kDepth, becomes the open one.
  ++count_;
  open_ = &ring_[(head_ + count_) % ring_.size()];
  changed_.notify_all();
}

void SimulationOutputs::stop_writer(bool finish_the_work) {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    (finish_the_work ? finishing_ : abandoning_) = true;
    changed_.notify_all();
  }
  writer_.join();
}

void SimulationOutputs::commit(const std::string& folder) {
  publish();
  stop_writer(true);
  if (error_) std::rethrow_exception(error_);
  if (dense_) {
    dense_->commit();
    std::printf("wrote %s/dense.csv (%zu points)\n", folder.c_str(), dense_rows_);
  }
  if (sparse_) {
    sparse_->commit();
    std::printf("wrote %s/sparse.csv (%zu points)\n", folder.c_str(), sparse_rows_);
  }
  if (log_) {
    log_->append(kRunLogEnd);
    log_->commit();
    std::printf("wrote %s/run.log (%zu steps)\n", folder.c_str(), log_steps_);
  }
}

}  // namespace imin_app
