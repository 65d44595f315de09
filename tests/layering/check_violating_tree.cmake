# The negative control of layering.include_rules: run on tests/layering/violating_tree/, which breaks every rule
# once, the check must fail and name each violation listed in violating_tree.expected (one expected text a line).
# The expected texts live in a data file so that no build file of the repository names a forbidden flag.
# Usage: cmake -DSOURCE_DIR=<tests/layering> -P check_violating_tree.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${SOURCE_DIR}/violating_tree
                        -P ${SOURCE_DIR}/check_include_rules.cmake
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0)
  message(FATAL_ERROR "the include rules accepted the violating tree:\n${out}${err}")
endif()
# The check's message is wrapped by CMake; compare with all whitespace runs folded to one space.
string(REGEX REPLACE "[ \t\r\n]+" " " report "${out}${err}")
file(STRINGS ${SOURCE_DIR}/violating_tree.expected expected_lines)
set(missing "")
foreach(expected IN LISTS expected_lines)
  string(FIND "${report}" "${expected}" at)
  if(at EQUAL -1)
    list(APPEND missing "${expected}")
  endif()
endforeach()
if(missing)
  list(JOIN missing "\n  " text)
  message(FATAL_ERROR "the include rules missed:\n  ${text}\nthey said:\n${out}${err}")
endif()
list(LENGTH expected_lines count)
message(STATUS "ok: the include rules refuse all ${count} violations of the violating tree")
