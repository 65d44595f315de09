// The float32 forward pass with 4 samples per vector, compiled for SSE2 (nn/CMakeLists.txt sets the flag on
// this file only; forward() calls it only when the processor has it).
#include "forward_lanes.hpp"
#include "forward_levels.hpp"

namespace nn::detail {

typedef float Lanes4 __attribute__((vector_size(16)));

void forward_sse2(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch) {
  forward_lanes<Lanes4, 4>(mlp, input, batch, output, scratch);
}

}  // namespace nn::detail
