// The Krauss parameter file CFM-RS and CFM-TS write: the calibrated max speed, max acceleration and max
// deceleration of a Krauss driver, as JSON:
//   {"format": "imin-krauss-parameters", "version": 1, "driver": "krauss1998" | "krauss",
//    "max_speed_mps": ..., "max_accel_mps2": ..., "max_decel_mps2": ..., "loss": ...}
// `imin simulate --driver krauss1998 --model F` and `imin eval --model F` run it.
#pragma once

#include <string>

#include "kernel/expected.hpp"
#include "learner/methods/krauss_calibration.hpp"

namespace imin_app {

// A calibrated parameter set and the driver it is for.
struct KraussModelFile {
  std::string driver = "krauss1998";
  learner::KraussParameters parameters;
  double loss = 0.0;
};

// Whether the file at `path` looks like a Krauss parameter file (a JSON object), not an .imn network.
bool is_krauss_model_file(const std::string& path);

// Reads and checks the file; the error names the path and the field.
kernel::Expected<KraussModelFile> read_krauss_model_file(const std::string& path);

// The same from the file's text (`path` names it in errors).
kernel::Expected<KraussModelFile> parse_krauss_model_file(const std::string& text, const std::string& path);

// The file's text.
std::string krauss_model_text(const KraussModelFile& file);

}  // namespace imin_app
