// RunSpec: everything that determines a simulation run (scenario, driver, seed, duration, cameras, dynamics and
// driver options), as the command line gives it and as run.log records it, and the step from it to a Model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/model_io.hpp"
#include "kernel/expected.hpp"
#include "kernel/model.hpp"
#include "kernel/model_builder.hpp"
#include "kernel/policy_input.hpp"
#include "kernel/spec/scenario_spec.hpp"

namespace imin_app {

// The inputs of one run; every field is written to run.log and read back by `imin replay`.
struct RunSpec {
  std::string scenario;
  std::string driver = "cityflow";
  std::uint64_t seed = 0;
  std::uint32_t realisation = 0;  // 0: the scenario as given; k >= 1: a tuning realisation (scenario_realisation.hpp)
  double duration_s = 0.0;        // 0: the scenario's default (300 s built-in, 3600 s from files)
  std::string cameras;            // empty: the scenario's default (ring: its four points; else signals)
  std::string dynamics = "ideal";
  std::string cityflow_version = "current";  // current (CityFlow 81ee0f4) or 2019 (the build of the paper's data)
  std::uint32_t substeps = 0;
  double idm_spread = 0.0;
  double idm_noise_mps2 = 0.0;
  double krauss_sigma = 0.5;
  bool signal_plan = true;
  bool policy_stop_lines = false;  // the policy driver keeps to stop lines and yields (kernel::Model)
  bool cityflow_cap = false;
  bool policy_teacher_forced = false;  // the cityflow driver's speed executed, the policy's recorded (issue 28)  // the
                                       // policy's speed capped by the cityflow driver's (kernel::Model; issue 28)
  std::uint32_t max_vehicles = 1u << 22;
  std::string model;           // policy driver: the .imn file
  bool policy_sample = false;  // policy driver: sample the Beta head instead of taking its mean
};

// A run ready to step: the loaded scenario, its compiled Model, and the hashes of the files it read.
struct PreparedRun {
  kernel::spec::ScenarioSpec scenario;
  kernel::Model model;
  std::vector<std::pair<std::string, std::uint64_t>> input_hashes;  // (path, canonical hash of its bytes)
  std::string cameras;                                              // the camera preset actually used
  double duration_s = 0.0;
  LoadedModelFile policy_file;  // policy driver: the network, read and checked
  kernel::PolicyInput policy;   // policy driver: what the simulator is given (points into policy_file)
};

// Loads the scenario, resolves defaults and builds the Model; the error is one line naming what is wrong.
kernel::Expected<PreparedRun> prepare_run(const RunSpec& spec);

// The canonical hash of the bytes of the file at `path` as 16 hex digits (run.log's and train.log's input hashes),
// or "unreadable".
std::string input_hash_hex(const std::string& path);

// The driver names `--driver` accepts, for help texts.
const char* driver_names();

// The key-value lines of `spec` for run.log ("key value"), in a fixed order.
std::vector<std::pair<std::string, std::string>> run_spec_fields(const RunSpec& spec);

// Sets the field `key` of `spec` from its run.log text; false when the key is unknown or the value malformed.
bool set_run_spec_field(RunSpec& spec, const std::string& key, const std::string& value);

}  // namespace imin_app
