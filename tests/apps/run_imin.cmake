# run_imin(<expected exit status> <arguments...>): runs ${IMIN} with the arguments, fails the test unless it exits
# with the expected status, and leaves its combined output in `output`. Shared by the CLI script tests.
function(run_imin expected_status)
  execute_process(COMMAND ${IMIN} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT "${status}" STREQUAL "${expected_status}")
    message(FATAL_ERROR "`imin ${ARGN}` exited with ${status}, expected ${expected_status}:\n${out}${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

# expect_imin(<expected exit status> <regular expression> <arguments...>): run_imin, then fails the test unless the
# combined output matches the expression; for the one-line refusals and reports the CLI tests check.
function(expect_imin expected_status pattern)
  run_imin(${expected_status} ${ARGN})
  if(NOT output MATCHES "${pattern}")
    message(FATAL_ERROR "`imin ${ARGN}` printed:\n${output}\nexpected to match: ${pattern}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()
