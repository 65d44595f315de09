# run_imin(<expected exit status> <arguments...>): runs ${IMIN} with the arguments, fails the test unless it exits
# with the expected status, and leaves its combined output in `output`. Shared by the CLI script tests.
function(run_imin expected_status)
  execute_process(COMMAND ${IMIN} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT "${status}" STREQUAL "${expected_status}")
    message(FATAL_ERROR "`imin ${ARGN}` exited with ${status}, expected ${expected_status}:\n${out}${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()
