# The cross-architecture check (docs/DETERMINISM.md): the same-bits list (tests/cross/same_bits.cpp) of this
# x86-64 build, of the same binary with glibc's FMA code paths switched off (GLIBC_TUNABLES; skipped, saying so, on
# a processor without FMA), and of the tree built for aarch64 by Debian's g++-aarch64-linux-gnu and run under
# qemu-aarch64 must be one list. A difference names the runs that differ.
# Usage: cmake -DNATIVE=<imin_same_bits> -DSOURCE_DIR=<repository> -DWORK_DIR=<folder> -P check_same_bits.cmake
find_program(cross_gxx aarch64-linux-gnu-g++)
find_program(qemu qemu-aarch64)
if(NOT cross_gxx OR NOT qemu)
  message(FATAL_ERROR "aarch64-linux-gnu-g++ or qemu-aarch64 not found: run tools/install-deps "
                      "(packages g++-aarch64-linux-gnu, qemu-user)")
endif()

# Runs `command` and sets `out` to its output; stops with its error output if it fails.
function(same_bits_list out what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE listing ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what}: the same-bits program failed (${status}):\n${errors}")
  endif()
  set(${out} "${listing}" PARENT_SCOPE)
endfunction()

# Fails naming every line where `listing` differs from the reference list.
function(require_equal reference listing what)
  if(listing STREQUAL reference)
    message(STATUS "${what}: the same ${line_count} lines")
    return()
  endif()
  string(REPLACE "\n" ";" want "${reference}")
  string(REPLACE "\n" ";" got "${listing}")
  set(report "")
  list(LENGTH want n)
  math(EXPR last "${n} - 1")
  foreach(k RANGE ${last})
    list(GET want ${k} w)
    list(LENGTH got m)
    set(g "(missing)")
    if(k LESS m)
      list(GET got ${k} g)
    endif()
    if(NOT w STREQUAL g)
      string(APPEND report "\n  x86-64: ${w}\n  ${what}: ${g}")
    endif()
  endforeach()
  message(FATAL_ERROR "${what} differs from this x86-64 build:${report}")
endfunction()

same_bits_list(native "x86-64" ${NATIVE})
string(REGEX MATCHALL "\n" newlines "${native}")
list(LENGTH newlines line_count)
message(STATUS "x86-64:\n${native}")
if(NOT line_count EQUAL 12)
  message(FATAL_ERROR "the same-bits list has ${line_count} lines; expected 12:\n${native}")
endif()

file(READ /proc/cpuinfo cpuinfo)
if(cpuinfo MATCHES "flags[^\n]* fma( |\n)")
  same_bits_list(no_fma "glibc without FMA" ${CMAKE_COMMAND} -E env GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA ${NATIVE})
  require_equal("${native}" "${no_fma}" "glibc's non-FMA paths (GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA)")
else()
  message(STATUS "skipped: glibc's non-FMA paths, because this processor has no FMA (they are the only ones)")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -G Ninja
                        -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/toolchain-aarch64-linux-gnu.cmake
                        -DCMAKE_BUILD_TYPE=Release -DIMIN_SAME_BITS_ONLY=ON
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "aarch64 configure failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR} --target imin_same_bits
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "aarch64 build failed:\n${out}${err}")
endif()
same_bits_list(aarch64 "aarch64" ${qemu} -L /usr/aarch64-linux-gnu ${WORK_DIR}/tests/cross/imin_same_bits)
require_equal("${native}" "${aarch64}" "aarch64 (qemu-aarch64)")
