# The Cortex-M4 images of the embedded check (embedded preset only): the exported policy with our startup and
# linker script, printing its outputs (policy_check.elf) or its instruction count (policy_count.elf).
foreach(image policy_check policy_count)
  add_executable(${image} policy_check.cpp startup.cpp)
  set_target_properties(${image} PROPERTIES SUFFIX ".elf")
  target_include_directories(${image} PRIVATE ${IMIN_POLICY_HEADER_DIR})
  target_compile_options(${image} PRIVATE -Wall -Wextra -Werror)
  target_link_options(${image} PRIVATE -nostartfiles -T ${CMAKE_CURRENT_SOURCE_DIR}/cm4.ld)
endforeach()
target_compile_definitions(policy_count PRIVATE IMIN_COUNT_INSTRUCTIONS)
