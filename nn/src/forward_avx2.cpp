// The float32 forward pass with 8 samples per vector, compiled for AVX2 (nn/CMakeLists.txt sets the flag on
// this file only; forward() calls it only when the processor has it).
#include "forward_lanes.hpp"
#include "forward_levels.hpp"

namespace nn::detail {

typedef float Lanes8 __attribute__((vector_size(32)));

void forward_avx2(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch) {
  forward_lanes<Lanes8, 8>(mlp, input, batch, output, scratch);
}

}  // namespace nn::detail
