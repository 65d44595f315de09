# The Cortex-M4 images of the embedded check (embedded preset only), from a folder of generated headers (the
# exported policy.h, the policy's .imn as policy_model.h, real observations): policy_check.elf runs the header and
# nn/ (this tree's Cortex-M4 build of the library) side by side and prints their outputs; policy_count.elf prints
# the header's instructions per inference. Our own startup and linker script.
foreach(image policy_check policy_count)
  add_executable(${image} policy_check.cpp startup.cpp)
  set_target_properties(${image} PROPERTIES SUFFIX ".elf")
  target_include_directories(${image} PRIVATE ${IMIN_POLICY_HEADER_DIR})
  target_link_libraries(${image} PRIVATE imin::nn)
  target_compile_options(${image} PRIVATE -Wall -Wextra -Werror)
  target_link_options(${image} PRIVATE -nostartfiles -T ${CMAKE_CURRENT_SOURCE_DIR}/cm4.ld)
endforeach()
target_compile_definitions(policy_count PRIVATE IMIN_COUNT_INSTRUCTIONS)
