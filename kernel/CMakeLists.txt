# kernel: the simulator. May include hal/, nn/, Eigen (fixed sizes or Map) and, in one file, SUNDIALS.
add_library(imin_kernel STATIC
  src/canonical_hash.cpp
  src/random/samplers.cpp
)
add_library(imin::kernel ALIAS imin_kernel)
target_include_directories(imin_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imin_kernel PUBLIC imin::nn imin::hal Eigen3::Eigen)
imin_target_defaults(imin_kernel)
add_subdirectory(spec)
