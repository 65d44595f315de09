# nn: inference only (float32 and fixed-point kernels, the Beta head, the .imn reader). Caller owns every buffer.
# Its kernels arrive with issue 4; until then the target carries only the layer's include path and its one
# permitted dependency, hal, so every layer above can already link it and the layering is fixed.
add_library(imin_nn INTERFACE)
add_library(imin::nn ALIAS imin_nn)
target_include_directories(imin_nn INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imin_nn INTERFACE imin::hal)
imin_target_defaults(imin_nn)
