# Configures and builds the tree with the Cortex-M4 toolchain (what the `embedded` preset does) into WORK_DIR,
# then checks that the hal/ library is Thumb code for ARM and that hal/ and nn/ reference no heap, exception or RTTI
# symbol (forbidden_symbols.cmake; nn/ no printf either).
# Usage: cmake -DSOURCE_DIR=... -DWORK_DIR=... -DARM_GXX=<arm-none-eabi-g++> -P check_embedded_build.cmake
if(NOT ARM_GXX OR NOT EXISTS "${ARM_GXX}")
  message(FATAL_ERROR "arm-none-eabi-g++ not found: run tools/install-deps (package gcc-arm-none-eabi)")
endif()
get_filename_component(toolchain_bin ${ARM_GXX} DIRECTORY)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -G Ninja
                        -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/toolchain-arm-none-eabi.cmake
                        -DCMAKE_BUILD_TYPE=MinSizeRel
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "embedded configure failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "embedded build failed:\n${out}${err}")
endif()

set(library ${WORK_DIR}/hal/libimin_hal.a)
if(NOT EXISTS ${library})
  message(FATAL_ERROR "embedded build did not produce ${library}")
endif()
execute_process(COMMAND ${toolchain_bin}/arm-none-eabi-readelf -h -A ${library} OUTPUT_VARIABLE header)
# GCC 12 names the architecture, not the core: Cortex-M4 is ARMv7E-M, microcontroller profile, Thumb-2 only.
if(NOT header MATCHES "Machine:[ \t]+ARM" OR NOT header MATCHES "Tag_CPU_arch: v7E-M"
   OR NOT header MATCHES "Tag_CPU_arch_profile: Microcontroller" OR NOT header MATCHES "Tag_THUMB_ISA_use: Thumb-2")
  message(FATAL_ERROR "${library} is not Cortex-M4 Thumb code:\n${header}")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/forbidden_symbols.cmake)
# nn/ may not reach printf either (newlib-nano's links the heap); hal/'s log formats with vsnprintf, by design.
foreach(entry "hal/libimin_hal.a;OFF" "nn/libimin_nn.a;ON")
  list(GET entry 0 library)
  list(GET entry 1 printf)
  if(NOT EXISTS ${WORK_DIR}/${library})
    message(FATAL_ERROR "embedded build did not produce ${WORK_DIR}/${library}")
  endif()
  imin_forbidden_symbols(${toolchain_bin}/arm-none-eabi-nm ${WORK_DIR}/${library} ${printf} bad)
  if(bad)
    message(FATAL_ERROR "${library} references heap, exception, RTTI or printf symbols:\n${bad}")
  endif()
endforeach()
message(STATUS "ok: hal/ and nn/ build for Cortex-M4 Thumb without heap, exceptions or RTTI (nn/ without printf)")
