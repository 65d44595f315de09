# Checks the layering and determinism include rules of DESIGN.md section 2 and STYLE.md on every source file:
#   hal/              includes only C library headers and its own;
#   elementary/       a leaf: includes only its own headers, and no I/O, clock, thread or random header;
#   nn/               may include hal/ only; kernel/ may include hal/ and nn/; neither reaches learner/ or apps/;
#   kernel/ and nn/   include no I/O, clock, thread or <random> header, C++ or C (<cstdio>, <stdio.h>, <time.h>,
#                     <pthread.h>, <unistd.h>, <sys/...>);
#   learner/          never reaches the command line (apps/imin's rooms commands/, formats/, io/);
#   apps/imin/        in rooms, each only below itself: io/ includes neither formats/ nor commands/, formats/ never
#                     commands/, and no file but main.cpp includes the dispatcher command_line.hpp;
#   everywhere        no <random>, no std::*_distribution, no std::lgamma (not thread-safe);
#   build files       every CMakeLists.txt, *.cmake and CMakePresets.json of the tree: no flag that lets the
#                     compiler change floating-point results (-ffast-math, -Ofast, -ffp-contract=fast or =on,
#                     -funsafe-math-optimizations, -fassociative-math, -freciprocal-math, -ffinite-math-only,
#                     -fno-signed-zeros, -march=native, -mtune=native); and cmake/ProjectOptions.cmake applies
#                     -ffp-contract=off and -fno-fast-math to every target.
# Usage: cmake -DSOURCE_DIR=<repository> -P check_include_rules.cmake
# (tests/layering/violating_tree/ breaks every rule once; it is skipped when the repository itself is checked.)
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
set(io_clock_thread "<(iostream|istream|ostream|fstream|sstream|chrono|thread|mutex|future|condition_variable|random|filesystem|ctime|cstdio|stdio\\.h|time\\.h|pthread\\.h|threads\\.h|unistd\\.h|sys/[a-z_/]+\\.h)>")

# In hal/, angle-bracket headers without a dot are the C++ library, except the <cxxx> wrappers of C headers.
check_layer(hal "\"(nn|kernel|learner|apps)/|<[a-z_]+>" "<c(stdarg|stddef|stdint|stdio|stdlib|string|math|limits)>"
            "hal/ may include only C library headers")
check_layer(elementary "\"[A-Za-z_]+/" "\"elementary/" "elementary/ is a leaf: it includes only its own headers")
check_layer(elementary "${io_clock_thread}" "" "elementary/ includes no I/O, clock, thread or random header")
check_layer(nn "\"(kernel|learner|apps)/" "" "nn/ may include only hal/ and elementary/")
check_layer(nn "${io_clock_thread}" "" "nn/ includes no I/O, clock, thread or random header")
check_layer(kernel "${upper_layers}" "" "kernel/ may include only hal/, nn/, Eigen and SUNDIALS")
check_layer(kernel "${io_clock_thread}" "" "kernel/ includes no I/O, clock, thread or random header")

set(app_rooms "\"(commands|formats|io)/|\"command_line\\.hpp\"")
check_layer(learner "${app_rooms}" "" "learner/ never reaches the command line")
check_layer(apps/imin/io "\"(commands|formats)/|\"command_line\\.hpp\"" "" "apps/imin/io/ is plumbing: it includes neither formats/ nor commands/")
check_layer(apps/imin/formats "\"commands/|\"command_line\\.hpp\"" "" "apps/imin/formats/ never includes a command")
check_layer(apps/imin/commands "\"command_line\\.hpp\"" "" "a command never includes the dispatcher")

# Project-wide determinism rules, on every source of ours.
file(GLOB_RECURSE all_sources ${SOURCE_DIR}/hal/* ${SOURCE_DIR}/elementary/* ${SOURCE_DIR}/nn/* ${SOURCE_DIR}/kernel/* ${SOURCE_DIR}/learner/*
     ${SOURCE_DIR}/apps/* ${SOURCE_DIR}/bench/*)
list(FILTER all_sources INCLUDE REGEX "\\.(hpp|h|cpp|c|in)$")
foreach(source ${all_sources})
  file(STRINGS ${source} lines REGEX "#[ \t]*include[ \t]*<random>|std::[a-z_]+_distribution|std::lgamma[ \t]*\\(")
  foreach(line ${lines})
    file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
    list(APPEND violations "${relative}: `${line}` (randomness and special functions must be the project's own)")
  endforeach()
endforeach()

# Every build file of the tree (not build folders, not the violating example when checking the repository).
file(GLOB_RECURSE build_files ${SOURCE_DIR}/CMakeLists.txt ${SOURCE_DIR}/*.cmake ${SOURCE_DIR}/CMakePresets.json)
list(FILTER build_files EXCLUDE REGEX "^${SOURCE_DIR}/(build[^/]*|\\.git)/")
list(FILTER build_files EXCLUDE REGEX "/CMakeFiles/")
list(REMOVE_ITEM build_files ${CMAKE_CURRENT_LIST_FILE})  # this check names the flags it looks for
if(NOT SOURCE_DIR MATCHES "/violating_tree$")
  list(FILTER build_files EXCLUDE REGEX "/tests/layering/violating_tree/")
endif()
set(unsafe_flags "-ffast-math|-Ofast|-ffp-contract=(fast|on)|-funsafe-math-optimizations|-fassociative-math|-freciprocal-math|-ffinite-math-only|-fno-signed-zeros|-march=native|-mtune=native")
foreach(build_file ${build_files})
  file(STRINGS ${build_file} lines REGEX "${unsafe_flags}")
  foreach(line ${lines})
    string(REGEX REPLACE "(^|[ \t])#.*$" "" code "${line}")  # a comment that names a flag is not the flag
    string(REGEX MATCHALL "${unsafe_flags}" flags "${code}")
    if(flags)
      file(RELATIVE_PATH relative ${SOURCE_DIR} ${build_file})
      list(JOIN flags ", " named)
      list(APPEND violations "${relative}: `${line}` (${named}: breaks the determinism contract)")
    endif()
  endforeach()
endforeach()
set(options_file ${SOURCE_DIR}/cmake/ProjectOptions.cmake)
set(required "add_compile_options\\([^)]*-ffp-contract=off[^)]*-fno-fast-math")
if(NOT EXISTS ${options_file})
  list(APPEND violations "cmake/ProjectOptions.cmake: missing (it must apply -ffp-contract=off -fno-fast-math to every target)")
else()
  file(STRINGS ${options_file} applied REGEX "^[ \t]*${required}")
  if(NOT applied)
    list(APPEND violations "cmake/ProjectOptions.cmake: no `add_compile_options(-ffp-contract=off -fno-fast-math)` (the determinism flags must apply to every target)")
  endif()
endif()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "include rules broken:\n  ${text}")
endif()
message(STATUS "ok: layering and determinism include rules hold")
