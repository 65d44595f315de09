# The Python package `imin` (issue 31): imin._core (pybind11) and the package's Python files, assembled in
# build/<preset>/python/imin so that PYTHONPATH=build/<preset>/python imports it. For Debian's /usr/bin/python3 and
# its packages (python3-pybind11, python3-numpy, python3-pytest: tools/install-deps python).
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian's Python, whose packages the module is built for")
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "imin: pybind11 not found, the Python package is not built (tools/install-deps python)")
  return()
endif()

pybind11_add_module(imin_python_core src/module.cpp src/cityflow_engine.cpp)
set_target_properties(imin_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                  ${CMAKE_BINARY_DIR}/python/imin)
target_link_libraries(imin_python_core PRIVATE imin::kernel imin::kernel_spec)

set(imin_python_files imin/__init__.py imin/cityflow.py)
foreach(file IN LISTS imin_python_files)
  configure_file(${file} ${CMAKE_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

if(IMIN_BUILD_TESTS)
  add_test(NAME python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${CMAKE_BINARY_DIR}/python;IMIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS python)
endif()
