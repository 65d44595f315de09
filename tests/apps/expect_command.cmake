# Runs PROGRAM with ARGUMENTS (a ;-list) and fails unless it exits with EXPECTED_STATUS and its combined output
# matches OUTPUT_REGEX. Usage: cmake -DPROGRAM=... -DARGUMENTS=... -DEXPECTED_STATUS=N -DOUTPUT_REGEX=... -P this
execute_process(COMMAND ${PROGRAM} ${ARGUMENTS} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(combined "${out}${err}")
if(NOT "${status}" STREQUAL "${EXPECTED_STATUS}")
  message(FATAL_ERROR "`imin ${ARGUMENTS}` exited with ${status}, expected ${EXPECTED_STATUS}; output:\n${combined}")
endif()
string(REGEX MATCH "${OUTPUT_REGEX}" found "${combined}")
if(found STREQUAL "")
  message(FATAL_ERROR "`imin ${ARGUMENTS}` output does not match /${OUTPUT_REGEX}/:\n${combined}")
endif()
message(STATUS "ok: exit ${status}, output matches /${OUTPUT_REGEX}/")
