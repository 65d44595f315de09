// The float32 forward pass with 16 samples per vector, compiled for AVX512 (nn/CMakeLists.txt sets the flag on
// this file only; forward() calls it only when the processor has it).
#include "forward_lanes.hpp"
#include "forward_levels.hpp"

namespace nn::detail {

typedef float Lanes16 __attribute__((vector_size(64)));

void forward_avx512(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch) {
  forward_lanes<Lanes16, 16>(mlp, input, batch, output, scratch);
}

}  // namespace nn::detail
