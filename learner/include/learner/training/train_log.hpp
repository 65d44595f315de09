// train.log: the record of a training run, beside its checkpoint, as run.log is of a simulation run. A text file
// of lines "key value":
//
//   imin-train-log 1
//   <key> <value>                  the run's identity, in the writer's order (method, scenario, seeds, the expert
//                                  and its hash, the method's settings, ...): a rerun whose identity is the same
//                                  continues from the checkpoint
//   iterations <n>                 the budget asked for, and
//   threads <n>                    the rollout threads: neither is part of the identity (a rerun may ask for more
//                                  iterations; results are the same for any thread count)
//   fact <key> <value>             what the method found in its inputs (ImIn-GAIL: the expert's gaps)
//   <unit> <k> <name> <value> ...  one record per iteration k (unit: iteration, epoch or evaluation), its figures
//                                  with values printed to round-trip exactly
//   resumed <k>                    a later command continued after iteration k
//   result <name> <value> ...      what the training produced (a calibration's best), once at its end
//
// Keys and figure names are single words; an identity value is the rest of its line.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/methods/method.hpp"

namespace learner {

// One iteration's record.
struct TrainLogRecord {
  std::uint64_t iteration = 0;
  std::vector<std::pair<std::string, double>> figures;
};

// The content of a train.log.
struct TrainLog {
  std::vector<std::pair<std::string, std::string>> identity;
  int iterations = 0;
  int threads = 1;
  std::vector<std::pair<std::string, std::string>> facts;
  std::string unit = "iteration";
  std::vector<TrainLogRecord> records;       // in iteration order
  std::vector<std::uint64_t> resumed_after;  // the iterations after which a later command continued
  std::vector<std::pair<std::string, double>> result;
};

// The log's text.
std::string format_train_log(const TrainLog& log);

// Parses the train.log text read from `path`; the error names the path, the line and what was expected there.
kernel::Expected<TrainLog> parse_train_log(const std::string& text, const std::string& path);

// Whether two logs record the same training: the same identity, field by field and in order (iterations, threads,
// facts and records aside).
bool same_training(const TrainLog& a, const TrainLog& b);

// The record of an iteration's report.
TrainLogRecord record_of(const IterationReport& report);

}  // namespace learner
