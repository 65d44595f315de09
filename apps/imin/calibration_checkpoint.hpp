// The checkpoint of a CFM-RS or CFM-TS run: the method, the training seed and every evaluation so far, as JSON
// (doubles printed to round-trip exactly):
//   {"format": "imin-calibration-checkpoint", "version": 1, "method": "cfm-rs", "seed": 1,
//    "evaluated": [[max_speed_mps, max_accel_mps2, max_decel_mps2, loss], ...]}
// `imin train --resume` replays these evaluations instead of simulating them again (learner::CalibrationLog).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "learner/methods/krauss_calibration.hpp"

namespace imin_app {

// What a calibration checkpoint holds.
struct CalibrationCheckpoint {
  std::string method;
  std::uint64_t seed = 0;
  std::vector<learner::CalibrationStep> evaluated;
};

// The checkpoint's text.
std::string calibration_checkpoint_text(const CalibrationCheckpoint& checkpoint);

// Reads and checks the checkpoint at `path`; the error names the path and the field or entry.
kernel::Expected<CalibrationCheckpoint> read_calibration_checkpoint(const std::string& path);

// The same from the checkpoint's text (`path` names it in errors).
kernel::Expected<CalibrationCheckpoint> parse_calibration_checkpoint(const std::string& text, const std::string& path);

}  // namespace imin_app
