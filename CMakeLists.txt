# imin: learning to simulate on sparse trajectory data (ImIn-GAIL) on a deterministic simulation kernel.
cmake_minimum_required(VERSION 3.25)
project(imin VERSION 0.1.0 DESCRIPTION "Learning to simulate on sparse trajectory data" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A bare-metal toolchain (the `embedded` preset) builds only the layers that must run on a controller.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(IMIN_EMBEDDED ON)
else()
  set(IMIN_EMBEDDED OFF)
endif()

option(IMIN_BUILD_TESTS "Build the test suite" ON)
option(IMIN_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
option(IMIN_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; the fuzz preset)" OFF)
option(IMIN_SAME_BITS_ONLY "Build only the libraries and tests/cross/'s same-bits program (the aarch64 check)" OFF)
set(IMIN_SANITIZERS "" CACHE STRING "Semicolon-separated -fsanitize= list for every target, e.g. address;undefined")

# The Python package (python/) links the static libraries into a shared module.
if(NOT IMIN_SANITIZERS AND NOT IMIN_EMBEDDED)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/ProjectOptions.cmake)

add_subdirectory(hal)
add_subdirectory(elementary)
add_subdirectory(nn)

# On the controller: the exported policy's check image, when a folder with an exported policy.h is given
# (`imin export --format c-header`; the embedded test passes it).
set(IMIN_POLICY_HEADER_DIR "" CACHE PATH "Folder of an exported policy.h to build the Cortex-M4 check image from")
if(IMIN_EMBEDDED AND IMIN_POLICY_HEADER_DIR)
  add_subdirectory(tests/embedded/policy)
endif()

if(NOT IMIN_EMBEDDED)
  if(CMAKE_CROSSCOMPILING)
    include(cmake/CrossDependencies.cmake)
  else()
    find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  endif()
  add_subdirectory(kernel)
  add_subdirectory(learner)
endif()
if(IMIN_SAME_BITS_ONLY)
  add_subdirectory(tests/cross)
elseif(NOT IMIN_EMBEDDED)
  add_subdirectory(apps/imin)
  if(IMIN_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(NOT IMIN_SANITIZERS)  # a sanitized extension would need its runtime preloaded into Python
    add_subdirectory(python)
  endif()
  if(IMIN_BUILD_BENCHMARKS)
    add_subdirectory(bench)
  endif()
  add_subdirectory(fuzz)
endif()
