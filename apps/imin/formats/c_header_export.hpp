// The C header `imin export` writes: the model's numbers as `const` arrays and a small C-callable inference
// function over them, self-contained (only <stdint.h>, and <math.h> for float models), with no heap, exceptions
// or RTTI, for a controller's firmware.
#pragma once

#include <string>

#include "nn/model_file.hpp"

namespace imin_app {

// The header text of `model` (float32 or int16 fixed point); `prefix` starts every identifier (e.g. "imin_policy").
// Fixed point: `int <prefix>_infer(const int16_t in[<inputs>], int16_t out[<outputs>])`, Q3.12 in and out, the
// same arithmetic as nn/ bit for bit, plus `<prefix>_beta_mean_q15`. Float: `<prefix>_infer(const float*, float*)`.
std::string c_header(const nn::Model& model, const std::string& prefix);

}  // namespace imin_app
