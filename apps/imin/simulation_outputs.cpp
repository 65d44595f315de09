#include "simulation_outputs.hpp"

#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "trajectory_csv.hpp"

namespace imin_app {

OutputSelection parse_outputs(const std::string& list) {
  OutputSelection selection;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (name == "dense") selection.dense = true;
    else if (name == "sparse") selection.sparse = true;
    else if (name == "summary") selection.summary = true;
    else if (name == "log") selection.log = true;
    else throw std::runtime_error("--outputs: `" + name + "` is not an output; expected a list of dense, sparse, summary, log");
    start = comma + 1;
  }
  return selection;
}

SimulationOutputs::SimulationOutputs(const kernel::Model& model, const std::string& folder,
                                     const OutputSelection& selection, const RunLog& header, bool writer_thread)
    : formatter_(model), digester_(model.spawns.size()) {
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

void SimulationOutputs::write(const StepRecord& record) {
  const std::size_t room = formatter_.max_row_bytes();
  for (const kernel::DensePoint& point : record.points) {
    if (dense_) {
      char* row = dense_->reserve(room);
      const std::size_t length = static_cast<std::size_t>(formatter_.format(point, row) - row);
      dense_->advance(length);
      ++dense_rows_;
      if (sparse_ && point.sighted) {
        sparse_->append(std::string_view(row, length));
        ++sparse_rows_;
      }
    } else if (sparse_ && point.sighted) {
      char* row = sparse_->reserve(room);
      sparse_->advance(static_cast<std::size_t>(formatter_.format(point, row) - row));
      ++sparse_rows_;
    }
  }
  if (log_) {
    char* line = log_->reserve(kRunLogStepMaxBytes);
    log_->advance(static_cast<std::size_t>(write_run_log_step(record.step, record.digest, line) - line));
    ++log_steps_;
  }
}

void SimulationOutputs::run_writer() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return count_ > 0 || finishing_ || abandoning_; });
    if (abandoning_ || (count_ == 0 && finishing_)) return;
    StepRecord& record = ring_[head_];
    lock.unlock();
    try {
      write(record);
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    record.points.clear();
    lock.lock();
    head_ = (head_ + 1) % kDepth;
    --count_;
    changed_.notify_all();
  }
}

void SimulationOutputs::add_step(std::size_t step, std::vector<kernel::DensePoint>& points,
                                 const kernel::State& state) {
  if (!writer_.joinable()) {
    direct_.step = step;
    std::swap(direct_.points, points);
    if (log_) direct_.digest = digester_.digest(state);
    write(direct_);
    std::swap(direct_.points, points);
    points.clear();
    return;
  }
  // The digest needs the state, which changes with the next step: taken here, before the record is queued.
  const kernel::StateDigest digest = log_ ? digester_.digest(state) : kernel::StateDigest{};
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return count_ < kDepth || error_; });
  if (error_) std::rethrow_exception(error_);
  StepRecord& record = ring_[(head_ + count_) % kDepth];
  lock.unlock();
  // The record is outside [head_, head_ + count_): the writer does not touch it until count_ grows.
  record.step = step;
  record.digest = digest;
  std::swap(record.points, points);
  lock.lock();
  ++count_;
  changed_.notify_all();
}

void SimulationOutputs::stop_writer(bool finish_the_work) {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    (finish_the_work ? finishing_ : abandoning_) = true;
  }
  changed_.notify_all();
  writer_.join();
}

void SimulationOutputs::commit(const std::string& folder) {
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
