# apps/imin: the command line. May use every layer and any file format or presentation concern.
find_package(CLI11 REQUIRED)

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

find_package(nlohmann_json 3.10 REQUIRED)

# The files a user hands to imin and their readers and writers (the fuzz targets of fuzz/ link only these).
add_library(imin_formats STATIC run_spec.cpp run_log.cpp trajectory_csv.cpp shortest_decimal.cpp expert_csv.cpp krauss_model_file.cpp
                                calibration_checkpoint.cpp model_io.cpp)
target_include_directories(imin_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(imin_formats PUBLIC imin::learner imin::kernel_spec imin::kernel imin::hal
                                          nlohmann_json::nlohmann_json)
imin_target_defaults(imin_formats)

# Everything but main, as a library the unit tests link too.
add_library(imin_app STATIC commands.cpp interruption.cpp simulate_command.cpp streamed_file.cpp
                            simulation_outputs.cpp trajectory_row_formatter.cpp eval_command.cpp train_command.cpp
                            c_header_export.cpp export_command.cpp
                            filled_gaps.cpp interpolate_command.cpp experiment_command.cpp
                            experiment/child_process.cpp experiment/experiment_plan.cpp
                            experiment/experiment_experts.cpp experiment/experiment_tables.cpp
                            experiment/experiment_plots.cpp)
target_include_directories(imin_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(imin_app PUBLIC imin_formats imin::learner imin::kernel_spec imin::kernel imin::hal CLI11::CLI11
                                      nlohmann_json::nlohmann_json)
imin_target_defaults(imin_app)

add_executable(imin main.cpp)
target_link_libraries(imin PRIVATE imin_app)
imin_target_defaults(imin)
