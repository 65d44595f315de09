# The embedded check: a real exported policy (make_test_policy -> imin export --quantize int16 -> policy.h) runs
# on the host and, cross-compiled with our startup and linker script, on a Cortex-M4 under
# `qemu-system-arm -M mps2-an386` with semihosting; the two outputs must be identical, bit for bit. The negative
# control changes one weight in the embedded image only and requires the outputs to differ.
# Usage: cmake -DIMIN=... -DMAKE_POLICY=... -DHOST_CXX=... -DARM_GXX=... -DQEMU=... -DSOURCE=<tests/embedded/policy>
#              -DSOURCE_DIR=<repository root>
#              -DWORK_DIR=... -P check_policy_on_cortex_m4.cmake
foreach(tool IMIN MAKE_POLICY HOST_CXX ARM_GXX QEMU)
  if(NOT ${tool} OR NOT EXISTS "${${tool}}")
    message(FATAL_ERROR "${tool} not found (`${${tool}}`): run tools/install-deps")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/altered")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "`${ARGN}` failed (${status}):\n${out}${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
  set(errors "${err}" PARENT_SCOPE)
endfunction()

run(${MAKE_POLICY} "${WORK_DIR}/policy.imn")
run(${IMIN} export --model "${WORK_DIR}/policy.imn" --quantize int16 --format c-header --out "${WORK_DIR}/policy.h")

# Host build of the same program.
run(${HOST_CXX} -std=c++20 -O2 -Wall -Wextra -Werror -fno-exceptions -fno-rtti -I "${WORK_DIR}"
    "${SOURCE}/policy_check.cpp" -o "${WORK_DIR}/policy_host")
run("${WORK_DIR}/policy_host")
set(host "${output}")

get_filename_component(arm_bin ${ARM_GXX} DIRECTORY)
# The images come from the embedded preset's toolchain (Cortex-M4, Thumb, soft float, no exceptions, no RTTI),
# given the folder of the exported header.
function(build_images header_dir build_dir)
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${build_dir}" -G Ninja
      -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/toolchain-arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release
      -DIMIN_POLICY_HEADER_DIR=${header_dir})
  run(${CMAKE_COMMAND} --build "${build_dir}" --target policy_check policy_count)
endfunction()
function(run_on_cortex_m4 elf result)
  # Semihosting output goes to QEMU's stderr with target=native.
  execute_process(COMMAND ${QEMU} -M mps2-an386 -nographic -monitor none -serial none ${ARGN}
                          -semihosting-config enable=on,target=native -kernel "${elf}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "qemu-system-arm ${elf} exited with ${status}:\n${out}${err}")
  endif()
  set(${result} "${err}" PARENT_SCOPE)
endfunction()

build_images("${WORK_DIR}" "${WORK_DIR}/build")
run_on_cortex_m4("${WORK_DIR}/build/tests/embedded/policy/policy_check.elf" target)
if(NOT host STREQUAL target)
  file(WRITE "${WORK_DIR}/host.txt" "${host}")
  file(WRITE "${WORK_DIR}/target.txt" "${target}")
  message(FATAL_ERROR "the Cortex-M4 outputs differ from the host's: diff ${WORK_DIR}/host.txt ${WORK_DIR}/target.txt")
endif()
string(REGEX MATCH "fnv1a [0-9a-f]+" hash "${host}")

# Negative control: one weight changed in the embedded image only.
file(READ "${WORK_DIR}/policy.h" header)
string(REGEX MATCH "imin_policy_w0\\[[0-9]+\\] = {\n    (-?[0-9]+)" first "${header}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "no first weight found in ${WORK_DIR}/policy.h")
endif()
math(EXPR changed "${CMAKE_MATCH_1} + 1")
string(REPLACE "${first}" "imin_policy_w0[352] = {\n    ${changed}" altered "${header}")
string(REGEX REPLACE "imin_policy_w0\\[352\\] = {\n    ${changed}" "&" check "${altered}")
file(WRITE "${WORK_DIR}/altered/policy.h" "${altered}")
build_images("${WORK_DIR}/altered" "${WORK_DIR}/altered/build")
run_on_cortex_m4("${WORK_DIR}/altered/build/tests/embedded/policy/policy_check.elf" altered_target)
if(altered_target STREQUAL host)
  message(FATAL_ERROR "negative control failed: an image with a changed weight gives the host's outputs")
endif()

# Instructions per inference (reported, not judged): SysTick under -icount shift=0 (40 instructions a tick).
run_on_cortex_m4("${WORK_DIR}/build/tests/embedded/policy/policy_count.elf" counted -icount shift=0)
string(STRIP "${counted}" counted)

execute_process(COMMAND ${arm_bin}/arm-none-eabi-size "${WORK_DIR}/build/tests/embedded/policy/policy_check.elf"
                OUTPUT_VARIABLE size)
message(STATUS "ok: Cortex-M4 == host (${hash}); a changed weight in the image changes its outputs; ${counted}\n${size}")
