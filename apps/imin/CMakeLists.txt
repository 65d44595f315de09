# apps/imin: the command line. May use every layer and any file format or presentation concern. Three rooms:
#   formats/   the files a user hands to imin or gets from it, each a reader and a writer side by side;
#   io/        the plumbing of a command-line program: atomic writes, locks, child processes, signals, streamed
#              files, errors as exceptions;
#   commands/  one file per subcommand (options, printing, one call into learner/ or kernel/), and the options they
#              share; command_line.cpp registers them. A command never includes command_line.hpp, io/ includes
#              neither formats/ nor commands/, formats/ never commands/ (tests/layering checks it).
find_package(CLI11 REQUIRED)

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

find_package(nlohmann_json 3.10 REQUIRED)

# The C kernels the C header exporter copies into every header (nn/c_export/), as string constants.
set(c_export_dir ${PROJECT_SOURCE_DIR}/nn/c_export)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/c_export_kernels.hpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/c_export_kernels.hpp
          "-DINPUTS=${c_export_dir}/imin_policy_q16.c;${c_export_dir}/imin_policy_f32.c"
          "-DNAMES=kPolicyKernelQ16;kPolicyKernelF32" -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${c_export_dir}/imin_policy_q16.c ${c_export_dir}/imin_policy_f32.c ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the C header's kernels" VERBATIM)

# The formats (the fuzz targets of fuzz/ link only these) and the io plumbing they write with.
add_library(imin_formats STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/generated/c_export_kernels.hpp
  formats/c_header_export.cpp
  formats/expert_csv.cpp
  formats/krauss_model_file.cpp
  formats/model_io.cpp
  formats/program_version.cpp
  formats/run_log.cpp
  formats/run_spec.cpp
  formats/shortest_decimal.cpp
  formats/simulation_outputs.cpp
  formats/trajectory_csv.cpp
  formats/trajectory_row_formatter.cpp
  io/atomic_file.cpp
  io/child_process.cpp
  io/folder_lock.cpp
  io/interruption.cpp
  io/progress_line.cpp
  io/streamed_file.cpp
)
target_include_directories(imin_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(imin_formats PUBLIC imin::learner imin::kernel_spec imin::kernel imin::hal
                                          nlohmann_json::nlohmann_json)
imin_target_defaults(imin_formats)

# Everything but main, as a library the unit tests link too.
add_library(imin_app STATIC
  command_line.cpp
  commands/eval_command.cpp
  commands/experiment_command.cpp
  commands/experiment/experiment_experts.cpp
  commands/experiment/experiment_plan.cpp
  commands/experiment/experiment_plots.cpp
  commands/experiment/experiment_tables.cpp
  commands/export_calibration.cpp
  commands/export_command.cpp
  commands/interpolate_command.cpp
  commands/method_options.cpp
  commands/run_options.cpp
  commands/stop_lines_note.cpp
  commands/simulate_command.cpp
  commands/train_command.cpp
  commands/two_step_expert.cpp
)
target_include_directories(imin_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# CLI11 and nlohmann-json are header-only and take most of each command's compile time: parsed once.
target_precompile_headers(imin_app PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core> <string> <vector>)
target_link_libraries(imin_app PUBLIC imin_formats imin::learner imin::kernel_spec imin::kernel imin::hal CLI11::CLI11
                                      nlohmann_json::nlohmann_json)
imin_target_defaults(imin_app)
imin_sanitized_without_optimisation(imin_app)

add_executable(imin main.cpp)
target_link_libraries(imin PRIVATE imin_app)
imin_target_defaults(imin)
