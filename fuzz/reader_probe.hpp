// Every reader of a file a user hands to imin, behind one call: what the reader made of some bytes, and whether
// that broke a promise (a refusal must be one non-empty line naming the file; an accepted file must also work:
// a model runs, a run.log and a checkpoint write back to what was read). The fuzz targets and the bad-input
// regression test (tests/apps/bad_inputs_test.cpp) both go through it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace imin_fuzz {

// The name inputs are read under, as a user's file would be named in an error.
inline constexpr const char* kInputName = "fuzz-input";

// What one reader made of one input.
struct ProbeOutcome {
  bool accepted = false;
  std::string message;    // the refusal, when not accepted
  std::string violation;  // empty unless a promise was broken (then what was broken)
};

// The readers, by the names of fixtures/fuzz-seeds/ and fixtures/bad-inputs/ folders: cityflow_config,
// cityflow_roadnet, cityflow_flow, signal_plan, trajectory_csv, model_file, run_log, training_checkpoint,
// krauss_model_file, calibration_checkpoint, and model_file_body and training_checkpoint_body (the same readers
// with the input's trailing CRC-32 made right first).
const std::vector<std::string>& reader_names();

// Runs `reader` on `size` bytes at `data`. Readers that need a network or a model get hangzhou_1x1's (data/);
// the config is read as if it sat in data/cityflow_example_1x1/. An unknown reader name is a violation.
ProbeOutcome probe_reader(const std::string& reader, const std::uint8_t* data, std::size_t size);

}  // namespace imin_fuzz
