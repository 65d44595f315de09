# nn: inference only (float32 and fixed-point kernels, activations, the Beta head, the .imn reader). Caller owns
# every buffer; nothing allocates. Builds for the host and, in the embedded preset, for a Cortex-M4.
add_library(imin_nn STATIC
  src/activation.cpp
  src/mlp.cpp
  src/beta_head.cpp
  src/model_file.cpp
)
# The SIMD float32 kernels (nn/src/forward_lanes.hpp), x86-64 only: each file gets its own instruction set, and
# forward() calls a file's kernel only on a processor that has it. No -mfma: the kernels must not fuse.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(imin_nn PRIVATE src/forward_sse2.cpp src/forward_avx2.cpp src/forward_avx512.cpp)
  set_source_files_properties(src/forward_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/forward_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
add_library(imin::nn ALIAS imin_nn)
target_include_directories(imin_nn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imin_nn PUBLIC imin::hal)
imin_target_defaults(imin_nn)
