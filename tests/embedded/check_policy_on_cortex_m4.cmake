# The embedded check. One int16 policy (POLICY_DIR: the exported policy.h, its .imn as policy_model.h, real
# observations) runs through the exported header and through nn/ itself, on the host (HOST_CHECK, built with this
# tree's flags) and, cross-compiled with the embedded preset's toolchain, our startup and linker script, on a
# Cortex-M4 under `qemu-system-arm -M mps2-an386` with semihosting. Required: on each side the header and nn/
# agree on every input, and the two sides print the same text, bit for bit. Negative control: one weight changed
# in the image's header only must make the target differ from the host and from nn/.
# Usage: cmake -DHOST_CHECK=... -DPOLICY_DIR=... -DARM_GXX=... -DQEMU=... -DSOURCE_DIR=<repository root>
#              -DWORK_DIR=... -P check_policy_on_cortex_m4.cmake
foreach(tool HOST_CHECK ARM_GXX QEMU)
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
endfunction()

# Requires the program's report of zero inputs where nn/ and the header differ.
function(expect_header_equals_nn text where)
  string(REGEX MATCH "inputs where nn/ and the header differ: ([0-9]+)" found "${text}")
  if(NOT found)
    message(FATAL_ERROR "${where}: the check program did not finish:\n${text}")
  endif()
  set(count "${CMAKE_MATCH_1}")
  if(NOT count EQUAL 0)
    string(REGEX MATCH "[^\n]*nn/ differs[^\n]*" first "${text}")
    message(FATAL_ERROR "${where}: nn/ and the exported header differ on ${count} inputs; first: ${first}")
  endif()
endfunction()

run("${HOST_CHECK}")
set(host "${output}")
expect_header_equals_nn("${host}" "host")

get_filename_component(arm_bin ${ARM_GXX} DIRECTORY)
# The images come from the embedded preset's toolchain (Cortex-M4, Thumb, soft float, no exceptions, no RTTI),
# with nn/ built by it, given the folder of the generated headers.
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

build_images("${POLICY_DIR}" "${WORK_DIR}/build")
# The linked image, nn/'s reader, forward pass and Beta head with the C library they pull in, holds no allocator.
execute_process(COMMAND ${arm_bin}/arm-none-eabi-nm "${WORK_DIR}/build/tests/embedded/policy/policy_check.elf"
                OUTPUT_VARIABLE symbols)
string(REGEX MATCHALL "[^\n]* (malloc|_malloc_r|free|_free_r|_sbrk|_sbrk_r|_Znw[^\n]*|_Zna[^\n]*)\n" heap "${symbols}")
if(heap)
  message(FATAL_ERROR "the Cortex-M4 image links a heap:\n${heap}")
endif()
run_on_cortex_m4("${WORK_DIR}/build/tests/embedded/policy/policy_check.elf" target)
expect_header_equals_nn("${target}" "Cortex-M4")
if(NOT host STREQUAL target)
  file(WRITE "${WORK_DIR}/host.txt" "${host}")
  file(WRITE "${WORK_DIR}/target.txt" "${target}")
  message(FATAL_ERROR "the Cortex-M4 outputs differ from the host's: diff ${WORK_DIR}/host.txt ${WORK_DIR}/target.txt")
endif()
string(REGEX MATCH "fnv1a [0-9a-f]+" hash "${host}")
string(REGEX MATCHALL "\n[0-9]+ " trials "\n${host}")
list(LENGTH trials trial_count)

# Negative control: one weight changed in the embedded image's header only.
file(COPY "${POLICY_DIR}/" DESTINATION "${WORK_DIR}/altered" FILES_MATCHING PATTERN "*.h")
file(READ "${WORK_DIR}/altered/policy.h" header)
string(REGEX MATCH "imin_policy_w0\\[[0-9]+\\] = {\n    (-?[0-9]+)" first "${header}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "no first weight found in ${POLICY_DIR}/policy.h")
endif()
math(EXPR changed "${CMAKE_MATCH_1} + 1")
string(REGEX REPLACE "= {\n    -?[0-9]+" "= {\n    ${changed}" replaced "${first}")
string(REPLACE "${first}" "${replaced}" altered "${header}")
file(WRITE "${WORK_DIR}/altered/policy.h" "${altered}")
build_images("${WORK_DIR}/altered" "${WORK_DIR}/altered/build")
run_on_cortex_m4("${WORK_DIR}/altered/build/tests/embedded/policy/policy_check.elf" altered_target)
if(altered_target STREQUAL host)
  message(FATAL_ERROR "negative control failed: an image with a changed weight gives the host's outputs")
endif()
if(NOT altered_target MATCHES "inputs where nn/ and the header differ: [1-9]")
  message(FATAL_ERROR "negative control failed: nn/ on the target agrees with a header whose weight was changed")
endif()

# Instructions per inference (reported, not judged): SysTick under -icount shift=0 (40 instructions a tick).
run_on_cortex_m4("${WORK_DIR}/build/tests/embedded/policy/policy_count.elf" counted -icount shift=0)
string(STRIP "${counted}" counted)

# Sizes: policy_count.elf is the exported header alone (with the counter), policy_check.elf adds nn/, the .imn
# and the observations.
execute_process(COMMAND ${arm_bin}/arm-none-eabi-size "${WORK_DIR}/build/tests/embedded/policy/policy_count.elf"
                        "${WORK_DIR}/build/tests/embedded/policy/policy_check.elf" OUTPUT_VARIABLE size)
message(STATUS "ok: Cortex-M4 == host and nn/ == exported header on ${trial_count} inputs (${hash}); "
               "a changed weight in the image's header changes its outputs; ${counted}\n${size}")
