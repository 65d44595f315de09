# apps/imin: the command line. May use every layer and any file format or presentation concern.
find_package(CLI11 REQUIRED)

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

find_package(nlohmann_json 3.10 REQUIRED)

add_executable(imin main.cpp commands.cpp run_spec.cpp run_log.cpp simulate_command.cpp trajectory_csv.cpp
                    model_io.cpp c_header_export.cpp export_command.cpp)
target_include_directories(imin PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(imin PRIVATE imin::learner imin::kernel_spec imin::kernel imin::hal CLI11::CLI11
                                   nlohmann_json::nlohmann_json)
imin_target_defaults(imin)
