# Negative control of the embedded symbol rules (forbidden_symbols.cmake): a Cortex-M4 library that allocates in
# every way the rules name (violating/uses_heap.cpp) must be refused, naming each symbol.
# Usage: cmake -DARM_GXX=... -DSOURCE=<tests/embedded> -DWORK_DIR=... -P check_forbidden_symbols_refuse.cmake
if(NOT ARM_GXX OR NOT EXISTS "${ARM_GXX}")
  message(FATAL_ERROR "arm-none-eabi-g++ not found: run tools/install-deps (package gcc-arm-none-eabi)")
endif()
get_filename_component(toolchain_bin ${ARM_GXX} DIRECTORY)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND ${ARM_GXX} -mcpu=cortex-m4 -mthumb -std=c++20 -fno-exceptions -fno-rtti -O1 -c
                        ${SOURCE}/violating/uses_heap.cpp -o ${WORK_DIR}/uses_heap.o
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cannot compile the violating example:\n${err}")
endif()
execute_process(COMMAND ${toolchain_bin}/arm-none-eabi-ar rcs ${WORK_DIR}/libviolating.a ${WORK_DIR}/uses_heap.o)
include(${SOURCE}/forbidden_symbols.cmake)
imin_forbidden_symbols(${toolchain_bin}/arm-none-eabi-nm ${WORK_DIR}/libviolating.a ON bad)
foreach(symbol posix_memalign aligned_alloc memalign valloc free snprintf "_ZnajRKSt9nothrow_t"
               "_ZnwjSt11align_val_tRKSt9nothrow_t")
  if(NOT bad MATCHES "[ \t]${symbol}(;|$)")
    message(FATAL_ERROR "the symbol rules let `${symbol}` through; they found:\n${bad}")
  endif()
endforeach()
message(STATUS "ok: the symbol rules refuse every allocator, aligned or nothrow new and printf")
