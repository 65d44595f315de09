# Compiles the probe with IMIN_LOG_MIN_LEVEL=2 and checks which format strings reached the object file:
# the warning's must (a positive control that the check can see strings), the debug and info ones must not.
file(MAKE_DIRECTORY ${WORK_DIR})
set(object ${WORK_DIR}/probe.o)
foreach(optimisation -O0 -O2)
  execute_process(COMMAND ${COMPILER} -std=c++20 ${optimisation} -DIMIN_LOG_MIN_LEVEL=2 -Wall -Wextra -Werror
                          -I${HAL_INCLUDE} -c ${PROBE} -o ${object}
                  RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "probe does not compile at ${optimisation}:\n${err}")
  endif()
  file(STRINGS ${object} strings REGEX "probe-[a-z]+-marker")
  list(JOIN strings " | " found)
  if(NOT found MATCHES "probe-warning-marker")
    message(FATAL_ERROR "${optimisation}: the enabled warning's format string is missing: the check is blind")
  endif()
  if(found MATCHES "probe-debug-marker|probe-info-marker")
    message(FATAL_ERROR "${optimisation}: a disabled message's format string reached the object file: ${found}")
  endif()
endforeach()
message(STATUS "ok: only the enabled level's format string is in the object file at -O0 and -O2")
