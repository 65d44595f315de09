# The same-bits program (same_bits.cpp): part of the test tree, and on its own in a cross build
# (IMIN_SAME_BITS_ONLY, which tests/cross/check_same_bits.cmake configures for aarch64).
add_executable(imin_same_bits same_bits.cpp)
target_link_libraries(imin_same_bits PRIVATE imin::kernel_spec imin::learner)
imin_target_defaults(imin_same_bits)
