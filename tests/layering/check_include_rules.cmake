# Checks the layering and determinism include rules of DESIGN.md section 2 and STYLE.md on every source file:
#   hal/              includes only C library headers and its own;
#   nn/               may include hal/ only; kernel/ may include hal/ and nn/; neither reaches learner/ or apps/;
#   kernel/ and nn/   include no I/O, clock, thread or <random> header;
#   everywhere        no <random>, no std::*_distribution, no std::lgamma (not thread-safe);
#   build files       no -march=native, -ffast-math or -Ofast.
# Usage: cmake -DSOURCE_DIR=<repository> -P check_include_rules.cmake
set(violations "")

# Records every include line of `layer` that matches `forbidden_regex` unless it also matches `allowed_regex`.
function(check_layer layer forbidden_regex allowed_regex reason)
  file(GLOB_RECURSE sources ${SOURCE_DIR}/${layer}/*.hpp ${SOURCE_DIR}/${layer}/*.h ${SOURCE_DIR}/${layer}/*.cpp
       ${SOURCE_DIR}/${layer}/*.c)
  foreach(source ${sources})
    file(STRINGS ${source} includes REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${includes})
      if(line MATCHES "${forbidden_regex}" AND NOT (allowed_regex AND line MATCHES "${allowed_regex}"))
        file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
        list(APPEND violations "${relative}: `${line}` (${reason})")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

set(upper_layers "\"(learner|apps|imin_app)/")
set(io_clock_thread "<(iostream|istream|ostream|fstream|sstream|chrono|thread|mutex|future|condition_variable|random|filesystem|ctime)>")

# In hal/, angle-bracket headers without a dot are the C++ library, except the <cxxx> wrappers of C headers.
check_layer(hal "\"(nn|kernel|learner|apps)/|<[a-z_]+>" "<c(stdarg|stddef|stdint|stdio|stdlib|string|math|limits)>"
            "hal/ may include only C library headers")
check_layer(nn "\"(kernel|learner|apps)/" "" "nn/ may include only hal/")
check_layer(nn "${io_clock_thread}" "" "nn/ includes no I/O, clock, thread or random header")
check_layer(kernel "${upper_layers}" "" "kernel/ may include only hal/, nn/, Eigen and SUNDIALS")
check_layer(kernel "${io_clock_thread}" "" "kernel/ includes no I/O, clock, thread or random header")

# Project-wide determinism rules, on every source of ours.
file(GLOB_RECURSE all_sources ${SOURCE_DIR}/hal/* ${SOURCE_DIR}/nn/* ${SOURCE_DIR}/kernel/* ${SOURCE_DIR}/learner/*
     ${SOURCE_DIR}/apps/* ${SOURCE_DIR}/bench/*)
list(FILTER all_sources INCLUDE REGEX "\\.(hpp|h|cpp|c|in)$")
foreach(source ${all_sources})
  file(STRINGS ${source} lines REGEX "#[ \t]*include[ \t]*<random>|std::[a-z_]+_distribution|std::lgamma[ \t]*\\(")
  foreach(line ${lines})
    file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
    list(APPEND violations "${relative}: `${line}` (randomness and special functions must be the project's own)")
  endforeach()
endforeach()

file(GLOB build_files ${SOURCE_DIR}/CMakeLists.txt ${SOURCE_DIR}/CMakePresets.json ${SOURCE_DIR}/cmake/*)
foreach(build_file ${build_files})
  file(STRINGS ${build_file} lines REGEX "-march=native|-ffast-math|-Ofast")
  foreach(line ${lines})
    if(line MATCHES "^[ \t]*#")
      continue()  # a comment that names the flag is not the flag
    endif()
    file(RELATIVE_PATH relative ${SOURCE_DIR} ${build_file})
    list(APPEND violations "${relative}: `${line}` (breaks the determinism contract)")
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "include rules broken:\n  ${text}")
endif()
message(STATUS "ok: layering and determinism include rules hold")
