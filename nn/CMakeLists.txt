# nn: inference only (float32 and fixed-point kernels, activations, the Beta head, the .imn reader). Caller owns
# every buffer; nothing allocates. Builds for the host and, in the embedded preset, for a Cortex-M4.
add_library(imin_nn STATIC
  src/activation.cpp
  src/mlp.cpp
  src/beta_head.cpp
  src/model_file.cpp
)
add_library(imin::nn ALIAS imin_nn)
target_include_directories(imin_nn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imin_nn PUBLIC imin::hal)
imin_target_defaults(imin_nn)
