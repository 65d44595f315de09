// The float32 C header `imin export` writes, against nn/ itself: the test policy (make_test_policy's float32
// .imn, embedded as policy_f32_model.h) through the header's imin_policy_infer and through nn::forward_reference
// and nn::forward, on the real observations and on 20,000 uniform inputs over [-8, 8); every output must have
// the same bits. Host only (the header's float path has no Cortex-M4 check yet). Prints the count of inputs that
// differ and exits 1 if there is one.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "nn/mlp.hpp"
#include "nn/model_file.hpp"
#include "policy_f32.h"
#include "policy_f32_model.h"
#include "policy_observations.h"

int main() {
  nn::Model model;
  nn::ModelError error;
  std::vector<std::uint32_t> storage(nn::model_storage_bytes(imin_policy_model, imin_policy_model_BYTES) / 4 + 1);
  if (!nn::read_model(imin_policy_model, imin_policy_model_BYTES, storage.data(), storage.size() * 4, &model,
                      &error) ||
      model.format != nn::NumberFormat::float32) {
    std::printf("policy_f32_model.h: refused: %s\n", error.message);
    return 1;
  }
  const nn::MlpF32 mlp = model.mlp_f32();
  std::vector<float> scratch(nn::scratch_elements(mlp, 1));
  std::uint32_t state = 2463534242u;
  float in[IMIN_POLICY_INPUTS], out[IMIN_POLICY_OUTPUTS], out_reference[IMIN_POLICY_OUTPUTS],
      out_nn[IMIN_POLICY_OUTPUTS];
  int differing = 0, trials = 0;
  for (int trial = 0; trial < IMIN_REAL_OBSERVATIONS + 20000; ++trial, ++trials) {
    for (int i = 0; i < IMIN_POLICY_INPUTS; ++i) {
      if (trial < IMIN_REAL_OBSERVATIONS) {
        in[i] = static_cast<float>(imin_real_observations[trial * IMIN_POLICY_INPUTS + i]) / 4096.0f;
      } else {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        in[i] = static_cast<float>(static_cast<std::int32_t>(state >> 16) - 32768) / 4096.0f;
      }
    }
    imin_policy_infer(in, out);
    nn::forward_reference(mlp, in, 1, out_reference, scratch.data());
    nn::forward(mlp, in, 1, out_nn, scratch.data());
    for (int o = 0; o < IMIN_POLICY_OUTPUTS; ++o) {
      const std::uint32_t header = std::bit_cast<std::uint32_t>(out[o]);
      if (header != std::bit_cast<std::uint32_t>(out_reference[o]) ||
          header != std::bit_cast<std::uint32_t>(out_nn[o])) {
        if (differing == 0) {
          std::printf("trial %d output %d: header %a, nn reference %a, nn %a\n", trial, o, static_cast<double>(out[o]),
                      static_cast<double>(out_reference[o]), static_cast<double>(out_nn[o]));
        }
        ++differing;
        break;
      }
    }
  }
  std::printf("inputs where nn/ and the float header differ: %d of %d\n", differing, trials);
  return differing == 0 ? 0 : 1;
}
