# nn: inference only (float32 and fixed-point kernels, activations, the Beta head, the .imn reader). Caller owns
# every buffer; nothing allocates. Builds for the host and, in the embedded preset, for a Cortex-M4.
add_library(imin_nn STATIC
  src/activation.cpp
  src/exp_log_f32.cpp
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

# The C kernels the C header exporter copies into every header (c_export/), compiled as themselves: C99, every
# warning an error, for the host and for the Cortex-M4 alike. A library, so that the symbol rule (tests/symbols/) reads it.
add_library(imin_c_export_check STATIC c_export/compile_check_q16.c c_export/compile_check_f32.c)
set_target_properties(imin_c_export_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(imin_c_export_check PRIVATE -Wall -Wextra -Werror -ffp-contract=off)
