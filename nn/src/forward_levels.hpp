// The per-instruction-set entry points of the SIMD float32 forward pass (forward_lanes.hpp compiled three times)
// and the processor checks that choose among them. Internal to nn/src.
#pragma once

#include <cstdint>

#include "nn/mlp.hpp"

namespace nn::detail {

// The most samples per vector of any kernel (AVX-512's 16); scratch_elements() sizes its blocks by it.
inline constexpr std::uint32_t kWidestLanes = 16;

#if defined(__x86_64__)
inline constexpr bool kHasX86Kernels = true;

// Whether the processor and the operating system support AVX2 (AVX-512F): the CPUID bits and the saved registers.
inline bool processor_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
inline bool processor_has_avx512f() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f");
}

// forward() with 4, 8 and 16 samples per vector; each is compiled for its own instruction set.
void forward_sse2(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch);
void forward_avx2(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch);
void forward_avx512(const MlpF32& mlp, const float* input, std::uint32_t batch, float* output, float* scratch);
#else
inline constexpr bool kHasX86Kernels = false;
inline bool processor_has_avx2() { return false; }
inline bool processor_has_avx512f() { return false; }
inline void forward_sse2(const MlpF32&, const float*, std::uint32_t, float*, float*) {}
inline void forward_avx2(const MlpF32&, const float*, std::uint32_t, float*, float*) {}
inline void forward_avx512(const MlpF32&, const float*, std::uint32_t, float*, float*) {}
#endif

}  // namespace nn::detail
