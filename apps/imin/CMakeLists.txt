# apps/imin: the command line. May use every layer and any file format or presentation concern.
find_package(CLI11 REQUIRED)

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

add_executable(imin main.cpp commands.cpp)
target_include_directories(imin PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(imin PRIVATE imin::learner imin::kernel imin::hal CLI11::CLI11)
imin_target_defaults(imin)
