# The test suite: GoogleTest binaries per layer (each TEST is its own ctest entry) plus script checks of the build
# rules (layering, compiled-out logs, CLI behaviour, the embedded build).
find_package(GTest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
include(GoogleTest)

# Allocation counting and golden files, linked as objects so the counting malloc always enters the binary.
add_library(imin_test_support OBJECT support/allocation_counter.cpp support/golden.cpp support/test_files.cpp)
target_include_directories(imin_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imin_test_support PUBLIC IMIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(imin_test_support PUBLIC GTest::gtest Eigen3::Eigen imin::hal)
imin_target_defaults(imin_test_support)

# Adds a GoogleTest binary whose tests ctest lists one by one, with the given labels.
# PRECOMPILED: GoogleTest and Eigen are parsed once for the binary, not once per test file (worth it for the
# binaries of many files only: the precompiled header itself costs about as much as three of them).
function(imin_add_gtest name)
  cmake_parse_arguments(ARG "PRECOMPILED" "" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE imin_test_support GTest::gtest_main ${ARG_LIBRARIES})
  if(ARG_PRECOMPILED)
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <Eigen/Core> <string> <vector>)
  endif()
  imin_target_defaults(${name})
  imin_sanitized_without_optimisation(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 300)
endfunction()

imin_add_gtest(support_tests LABELS support
  SOURCES support/allocation_counter_test.cpp support/golden_test.cpp)

imin_add_gtest(hal_tests LABELS hal LIBRARIES imin::hal
  SOURCES hal/log_test.cpp hal/clock_test.cpp hal/fatal_test.cpp hal/file_test.cpp hal/text_writer_test.cpp)

imin_add_gtest(elementary_tests LABELS elementary LIBRARIES imin::elementary
  SOURCES elementary/exponential_test.cpp elementary/activations_test.cpp elementary/trigonometric_test.cpp)

imin_add_gtest(kernel_tests LABELS kernel LIBRARIES imin::kernel
  SOURCES kernel/canonical_hash_test.cpp kernel/random/philox_test.cpp kernel/random/random_stream_test.cpp
          kernel/random/samplers_test.cpp)

# The kernel's private code (kernel/src): the dynamics against ERKStep, the drivers' discrete safe speed.
imin_add_gtest(kernel_dynamics_tests LABELS kernel LIBRARIES imin::kernel
  SOURCES kernel/dynamics/ideal_rk4_test.cpp kernel/drivers/safe_speed_test.cpp)
target_include_directories(kernel_dynamics_tests PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)

imin_add_gtest(kernel_spec_tests LABELS kernel LIBRARIES imin::kernel_spec nlohmann_json::nlohmann_json
  SOURCES kernel/spec/cityflow_roadnet_test.cpp kernel/spec/cityflow_flow_test.cpp kernel/spec/signal_plan_test.cpp
          kernel/spec/cityflow_scenario_test.cpp kernel/spec/route_planner_test.cpp kernel/spec/rapidjson_number_test.cpp)
target_include_directories(kernel_spec_tests PRIVATE ${PROJECT_SOURCE_DIR}/kernel/spec/src)

imin_add_gtest(learner_tests PRECOMPILED LABELS learner LIBRARIES imin::learner imin::kernel_spec
  SOURCES learner/data/expert_gaps_test.cpp
          learner/data/gap_filling_test.cpp
          learner/data/interpolation_set_test.cpp
          learner/distributions/beta_distribution_test.cpp
          learner/distributions/beta_policy_test.cpp
          learner/eval/evaluation_test.cpp
          learner/eval/metrics_test.cpp
          learner/eval/released_metrics_test.cpp
          learner/export/quantizer_bound_test.cpp
          learner/export/quantizer_test.cpp
          learner/export/committed_interpolators_test.cpp
          learner/math/special_functions_test.cpp
          learner/methods/adversarial_options_test.cpp
          learner/methods/behavioural_cloning_test.cpp
          learner/methods/gail_trainer_test.cpp
          learner/methods/released_imin_gail_test.cpp
          learner/methods/imin_gail_trainer_test.cpp
          learner/methods/krauss_calibration_test.cpp
          learner/methods/method_kind_test.cpp
          learner/methods/method_test.cpp
          learner/nets/dense_products_test.cpp
          learner/nets/discriminator_test.cpp
          learner/nets/reconstruction_discriminator_test.cpp
          learner/nets/gradient_penalty_test.cpp
          learner/nets/indnet_test.cpp
          learner/nets/trainable_mlp_test.cpp
          learner/optim/adam_test.cpp
          learner/rl/advantage_test.cpp
          learner/rl/reward_scale_test.cpp
          learner/rl/rollout_test.cpp
          learner/rl/trpo_properties_test.cpp
          learner/rl/trpo_test.cpp
          learner/rl/trpo_trainer_test.cpp
          learner/training/checkpoint_test.cpp
          learner/training/runner_test.cpp
          learner/training/train_log_test.cpp)

# The include rules of DESIGN.md section 2 and STYLE.md, read from the sources themselves.
add_test(NAME layering.include_rules
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_include_rules.cmake)
set_tests_properties(layering.include_rules PROPERTIES LABELS layering)

# Log messages below IMIN_LOG_MIN_LEVEL leave no format string in the object file.
add_test(NAME hal.log_messages_compile_out
         COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DHAL_INCLUDE=${PROJECT_SOURCE_DIR}/hal/include
                 -DPROBE=${CMAKE_CURRENT_SOURCE_DIR}/hal/log_compile_out_probe.cpp
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/log_compile_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/hal/check_log_compile_out.cmake)
set_tests_properties(hal.log_messages_compile_out PROPERTIES LABELS hal)

# The command line: version, help, unknown commands and not-yet-built commands, with exact exit statuses.
function(imin_add_cli_test name expected_status output_regex)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:imin> "-DARGUMENTS=${ARGN}"
                   -DEXPECTED_STATUS=${expected_status} "-DOUTPUT_REGEX=${output_regex}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/expect_command.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
imin_add_cli_test(version 0 "^imin ${PROJECT_VERSION} \\(" --version)
imin_add_cli_test(help_lists_every_command 0
  "simulate.*replay.*export.*train.*eval.*interpolate.*experiment" --help)
imin_add_cli_test(no_arguments_prints_help 0 "Subcommands:")
imin_add_cli_test(unknown_command_is_a_usage_error 2 "bogus" bogus)
imin_add_cli_test(unknown_flag_is_a_usage_error 2 "--frobnicate" --frobnicate)
imin_add_cli_test(experiment_refuses_an_unknown_dataset 1
  "^imin: error: --scenarios ring,nowhere: unknown dataset 'nowhere'; expected ring, intersection, la_1x4 or hangzhou_4x4"
  experiment --scenarios ring,nowhere --out unused)
imin_add_cli_test(experiment_refuses_a_bad_rate 1
  "^imin: error: --rates 2,150: '150' is not a whole percentage from 1 to 100" experiment --rates 2,150 --out unused)
imin_add_cli_test(simulate_refuses_an_unknown_scenario 1
  "^imin: error: --scenario nowhere: unknown scenario; expected one of ring, ring:N, intersection, grid:RxC, hangzhou_4x4"
  simulate --scenario nowhere --out unused)
imin_add_cli_test(simulate_refuses_an_unknown_driver 1 "^imin: error: --driver bogus: unknown driver; expected one of"
  simulate --scenario ring --driver bogus --out unused)
imin_add_cli_test(simulate_refuses_a_bad_camera_preset 1 "^imin: error: --cameras rate:2: expected none, signals"
  simulate --scenario ring --cameras rate:2 --out unused)
imin_add_cli_test(simulate_refuses_too_many_vehicles 1
  "^imin: error: .*flow.json: the flows create more than 100 vehicles in 3600 s; expected at most the vehicle capacity"
  simulate --scenario hangzhou_4x4 --max-vehicles 100 --out unused)
imin_add_cli_test(simulate_refuses_a_negative_duration 2 "--duration: Value -5 not in range"
  simulate --scenario ring --duration -5 --out unused)
imin_add_cli_test(simulate_refuses_a_missing_config 1 "^imin: error: /.*/missing/config.json: cannot read: no such file"
  simulate --scenario missing/config.json --out unused)
imin_add_cli_test(replay_refuses_a_missing_log 1 "^imin: error: missing/run.log: cannot read: no such file"
  replay missing/run.log)

# simulate twice = same state_hash; replay says identical; an altered log names the step and the field.
foreach(pair "ring;idm" "intersection;cityflow" "hangzhou_4x4;krauss")
  list(GET pair 0 scenario)
  list(GET pair 1 driver)
  add_test(NAME cli.simulate_and_replay_${scenario}_${driver}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:imin> -DSCENARIO=${scenario} -DDRIVER=${driver}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/simulate_and_replay/${scenario}_${driver}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/simulate_and_replay.cmake)
  set_tests_properties(cli.simulate_and_replay_${scenario}_${driver} PROPERTIES LABELS cli)
endforeach()

# Replay against real divergences: a changed input file or recorded parameter is named, with the first step and
# field where it acts.
add_test(NAME cli.replay_finds_real_divergences
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:imin> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/replay_divergences
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/replay_finds_real_divergences.cmake)
set_tests_properties(cli.replay_finds_real_divergences PROPERTIES LABELS cli)

# --outputs subsets write exactly their files, identical to the full run's; streamed outputs appear only at the
# end (SIGINT leaves nothing, SIGKILL only temporaries that the next run removes).
add_test(NAME cli.simulate_outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/simulate_outputs.sh $<TARGET_FILE:imin>
                 ${CMAKE_CURRENT_BINARY_DIR}/simulate_outputs)
set_tests_properties(cli.simulate_outputs PROPERTIES LABELS "cli;reliability" TIMEOUT 300)

# The paper's CityFlow build: recorded in run.log and summary.json, replayed identical; a bad value refused.
add_test(NAME cli.simulate_and_replay_la_1x4_cityflow_2019
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:imin> -DSCENARIO=la_1x4 -DDRIVER=cityflow -DCITYFLOW_VERSION=2019
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/simulate_and_replay/la_1x4_cityflow_2019
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/simulate_and_replay.cmake)
set_tests_properties(cli.simulate_and_replay_la_1x4_cityflow_2019 PROPERTIES LABELS cli)
imin_add_cli_test(simulate_refuses_an_unknown_cityflow_version 1
  "^imin: error: --cityflow-version 2018: expected current \\(CityFlow 81ee0f4\\) or 2019"
  simulate --scenario la_1x4 --cityflow-version 2018 --out unused)

# hal/ and nn/ cross-compile for a Cortex-M4 (the `embedded` preset) without exceptions, RTTI or heap.
find_program(IMIN_ARM_GXX arm-none-eabi-g++)
add_test(NAME embedded.hal_and_nn_build_for_cortex_m4
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embedded
                 -DARM_GXX=${IMIN_ARM_GXX} -P ${CMAKE_CURRENT_SOURCE_DIR}/embedded/check_embedded_build.cmake)
set_tests_properties(embedded.hal_and_nn_build_for_cortex_m4 PROPERTIES LABELS "embedded;toolchain" TIMEOUT 600)
add_test(NAME embedded.symbol_rules_refuse_a_violating_library
         COMMAND ${CMAKE_COMMAND} -DARM_GXX=${IMIN_ARM_GXX} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/embedded
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embedded_violating
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/embedded/check_forbidden_symbols_refuse.cmake)
set_tests_properties(embedded.symbol_rules_refuse_a_violating_library PROPERTIES LABELS "embedded;toolchain")

# The files clang-format keeps (tools/formatted-files) are as it writes them.
find_program(IMIN_CLANG_FORMAT clang-format)
add_test(NAME style.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-format ${IMIN_CLANG_FORMAT})
set_tests_properties(style.clang_format PROPERTIES LABELS layering)

# The negative control of layering.include_rules: a tree that breaks each rule once must be refused, naming each.
add_test(NAME layering.include_rules_refuse_a_violating_tree
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_violating_tree.cmake)
set_tests_properties(layering.include_rules_refuse_a_violating_tree PROPERTIES LABELS layering)

# The symbol rule (tests/symbols/check_libm_symbols.cmake): no libm function that is not correctly rounded in the
# run phase's libraries (elementary/, nn/ and the C kernel it exports, the kernel with its build phase) nor in the
# learner's export path; and its negative control, a library that calls three of them.
set(imin_run_phase_libraries "$<TARGET_FILE:imin_elementary>|$<TARGET_FILE:imin_nn>|$<TARGET_FILE:imin_c_export_check>|$<TARGET_FILE:imin_kernel>|$<TARGET_FILE:imin_kernel_spec>|$<TARGET_FILE:imin_hal>")
add_test(NAME symbols.libm_rule_run_phase
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLIBRARIES=${imin_run_phase_libraries}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/symbols/check_libm_symbols.cmake)
add_test(NAME symbols.libm_rule_learner_export
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLIBRARIES=$<TARGET_FILE:imin_learner>"
                 "-DMEMBERS=^(quantizer|quantization_check)\\.cpp\\.o$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/symbols/check_libm_symbols.cmake)
add_library(imin_symbols_violating STATIC symbols/violating_libm.cpp)
imin_target_defaults(imin_symbols_violating)
add_test(NAME symbols.libm_rule_refuses_a_violating_library
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLIBRARIES=$<TARGET_FILE:imin_symbols_violating>"
                 "-DEXPECT=exp|log1pf|hypot" -P ${CMAKE_CURRENT_SOURCE_DIR}/symbols/check_libm_symbols.cmake)
set_tests_properties(symbols.libm_rule_run_phase symbols.libm_rule_learner_export
                     symbols.libm_rule_refuses_a_violating_library PROPERTIES LABELS layering)

# The cross-architecture check: the same-bits list (tests/cross/) of this build, under glibc's non-FMA paths, and
# of the tree built for aarch64 and run under qemu-aarch64, must be one list. It builds a tree of its own, once.
add_subdirectory(cross)
add_test(NAME cross.same_bits_on_x86_64_without_fma_and_on_aarch64
         COMMAND ${CMAKE_COMMAND} -DNATIVE=$<TARGET_FILE:imin_same_bits> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross_aarch64
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cross/check_same_bits.cmake)
set_tests_properties(cross.same_bits_on_x86_64_without_fma_and_on_aarch64 PROPERTIES LABELS "toolchain;cross"
                     TIMEOUT 1200 COST 600)

imin_add_gtest(app_tests PRECOMPILED LABELS cli LIBRARIES imin_app
  SOURCES apps/commands/experiment_tables_test.cpp apps/formats/c_header_export_test.cpp apps/formats/expert_csv_test.cpp
          apps/formats/shortest_decimal_test.cpp apps/formats/trajectory_row_formatter_test.cpp
          apps/formats/simulation_outputs_test.cpp apps/io/streamed_file_test.cpp)

imin_add_gtest(kernel_sim_tests PRECOMPILED LABELS kernel LIBRARIES imin::kernel_spec imin::learner
  SOURCES kernel/sim/cityflow_conformance_test.cpp kernel/sim/simulator_test.cpp kernel/sim/allocation_test.cpp
          kernel/sim/physics_test.cpp kernel/sim/model_builder_test.cpp
          kernel/sim/golden_runs_test.cpp kernel/sim/la_floor_test.cpp kernel/sim/policy_driver_test.cpp
          kernel/sim/idm_driver_test.cpp kernel/sim/state_digester_test.cpp
          kernel/scenarios/scenario_realisation_test.cpp)

imin_add_gtest(nn_tests LABELS nn LIBRARIES imin::nn
  SOURCES nn/activation_test.cpp nn/c_export_test.cpp nn/mlp_test.cpp nn/model_file_test.cpp nn/tanh_f32_test.cpp
          nn/exp_log_f32_test.cpp)
target_include_directories(nn_tests PRIVATE ${PROJECT_SOURCE_DIR}/nn/c_export)

# The int16 policy on a Cortex-M4 (QEMU mps2-an386) against the host, bit for bit, through the exported header
# and through nn/ itself. The inputs are made at build time: the test policy and real observations
# (make_test_policy), its int16 .imn and C header (`imin export`, as a user makes them), the .imn as a C array.
add_executable(make_test_policy embedded/policy/make_test_policy.cpp)
target_link_libraries(make_test_policy PRIVATE imin::learner imin::kernel_spec imin::hal)
imin_target_defaults(make_test_policy)
set(policy_dir ${CMAKE_CURRENT_BINARY_DIR}/embedded_policy/generated)
add_custom_command(
  OUTPUT ${policy_dir}/policy.h ${policy_dir}/policy_model.h ${policy_dir}/policy_observations.h
         ${policy_dir}/float/policy_f32.h ${policy_dir}/float/policy_f32_model.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${policy_dir}/float
  COMMAND make_test_policy ${policy_dir}/policy.imn ${policy_dir}/policy_observations.h
  COMMAND imin export --model ${policy_dir}/policy.imn --format c-header --out ${policy_dir}/float/policy_f32.h
  COMMAND ${CMAKE_COMMAND} -DINPUT=${policy_dir}/policy.imn -DOUTPUT=${policy_dir}/float/policy_f32_model.h
          -DNAME=imin_policy_model -P ${CMAKE_CURRENT_SOURCE_DIR}/embedded/embed_file.cmake
  COMMAND imin export --model ${policy_dir}/policy.imn --quantize int16 --format imn --out ${policy_dir}/policy_q16.imn
  COMMAND imin export --model ${policy_dir}/policy_q16.imn --format c-header --out ${policy_dir}/policy.h
  COMMAND ${CMAKE_COMMAND} -DINPUT=${policy_dir}/policy_q16.imn -DOUTPUT=${policy_dir}/policy_model.h
          -DNAME=imin_policy_model -P ${CMAKE_CURRENT_SOURCE_DIR}/embedded/embed_file.cmake
  DEPENDS make_test_policy imin ${CMAKE_CURRENT_SOURCE_DIR}/embedded/embed_file.cmake
  COMMENT "Exporting the embedded check's policy" VERBATIM)
# The host side of the check: the same program, compiled with this tree's flags (sanitizers included) and nn/.
add_executable(policy_check_host embedded/policy/policy_check.cpp ${policy_dir}/policy.h ${policy_dir}/policy_model.h
               ${policy_dir}/policy_observations.h)
target_include_directories(policy_check_host PRIVATE ${policy_dir})
target_link_libraries(policy_check_host PRIVATE imin::nn)
target_compile_options(policy_check_host PRIVATE -Wall -Wextra -Werror -fno-exceptions -fno-rtti)
# The float32 header against nn/ on the host, bit for bit (tests/embedded/policy/float_header_check.cpp).
add_executable(float_header_check embedded/policy/float_header_check.cpp ${policy_dir}/float/policy_f32.h
               ${policy_dir}/float/policy_f32_model.h ${policy_dir}/policy_observations.h)
target_include_directories(float_header_check PRIVATE ${policy_dir}/float ${policy_dir})
target_link_libraries(float_header_check PRIVATE imin::nn)
imin_target_defaults(float_header_check)
add_test(NAME nn.float_header_matches_nn COMMAND float_header_check)
set_tests_properties(nn.float_header_matches_nn PROPERTIES LABELS nn)
find_program(IMIN_QEMU_ARM qemu-system-arm)
add_test(NAME embedded.policy_on_cortex_m4_matches_the_host
         COMMAND ${CMAKE_COMMAND} -DHOST_CHECK=$<TARGET_FILE:policy_check_host> -DPOLICY_DIR=${policy_dir}
                 -DARM_GXX=${IMIN_ARM_GXX} -DQEMU=${IMIN_QEMU_ARM} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embedded_policy/run
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/embedded/check_policy_on_cortex_m4.cmake)
set_tests_properties(embedded.policy_on_cortex_m4_matches_the_host PROPERTIES LABELS "embedded;toolchain" TIMEOUT 600)
# Trained models of results/ on four cores under QEMU (Cortex-M4, M4F, M0+, RV32) against nn/ on the host, bit for
# bit (tests/embedded/cores/check_models_on_cores.cmake): make_check_inputs writes each model's rows and nn/'s
# reference; the check exports each model's header (`imin export`, as a user would) and builds model_check.c for
# the host and each core.
add_executable(make_check_inputs embedded/cores/make_check_inputs.cpp)
target_link_libraries(make_check_inputs PRIVATE imin::learner imin::kernel_spec imin::hal)
imin_target_defaults(make_check_inputs)
find_program(IMIN_QEMU_RISCV32 qemu-system-riscv32)
find_program(IMIN_RISCV_GCC riscv64-unknown-elf-gcc)
add_test(NAME embedded.trained_models_on_four_cores_match_nn
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DMAKE_INPUTS=$<TARGET_FILE:make_check_inputs>
                 -DARM_GXX=${IMIN_ARM_GXX} -DQEMU_ARM=${IMIN_QEMU_ARM} -DQEMU_RISCV32=${IMIN_QEMU_RISCV32}
                 -DRISCV_GCC=${IMIN_RISCV_GCC} -DHOST_CC=${CMAKE_C_COMPILER} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embedded_cores
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/embedded/cores/check_models_on_cores.cmake)
set_tests_properties(embedded.trained_models_on_four_cores_match_nn PROPERTIES LABELS "embedded;toolchain" TIMEOUT 900)
add_test(NAME cli.export_and_policy_driver
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DMAKE_POLICY=$<TARGET_FILE:make_test_policy>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/export_and_policy
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/export_and_policy.cmake)
set_tests_properties(cli.export_and_policy_driver PROPERTIES LABELS cli)
add_test(NAME cli.committed_models_evaluate_to_their_results
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/committed_models
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/committed_models.cmake)
set_tests_properties(cli.committed_models_evaluate_to_their_results PROPERTIES LABELS cli)
add_test(NAME cli.eval_scores_a_policy_against_an_expert
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DMAKE_POLICY=$<TARGET_FILE:make_test_policy>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/eval_command
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/eval_command.cmake)
set_tests_properties(cli.eval_scores_a_policy_against_an_expert PROPERTIES LABELS cli)
add_test(NAME cli.train_gail_and_bc
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/train_command
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/train_command.cmake)
set_tests_properties(cli.train_gail_and_bc PROPERTIES LABELS cli COST 150)
add_test(NAME cli.imin_gail_interpolate_and_two_step
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/imin_gail_command
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/imin_gail_command.cmake)
set_tests_properties(cli.imin_gail_interpolate_and_two_step PROPERTIES LABELS cli COST 400)
# Under the sanitizers (several times slower) its --jobs 1 rerun covers GAIL's and BC's rows only (SMALL).
add_test(NAME cli.experiment_tables_figures_and_resume
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/experiment_command
                 "-DSMALL=${IMIN_SANITIZERS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/experiment_command.cmake)
set_tests_properties(cli.experiment_tables_figures_and_resume PROPERTIES LABELS cli TIMEOUT 600 COST 800)
add_executable(make_problem_models apps/make_problem_models.cpp)
target_link_libraries(make_problem_models PRIVATE imin::learner imin::hal)
add_test(NAME cli.problem_models_are_refused
         COMMAND ${CMAKE_COMMAND} -DIMIN=$<TARGET_FILE:imin> -DMAKE_PROBLEM_MODELS=$<TARGET_FILE:make_problem_models>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/problem_models
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/apps/problem_models.cmake)
set_tests_properties(cli.problem_models_are_refused PROPERTIES LABELS cli)

# Every reader of user files, through fuzz/'s probe: the seeds are accepted, the bad inputs refused clearly.
imin_add_gtest(reader_probe_tests LABELS reliability LIBRARIES imin_reader_probe
  SOURCES fuzz/reader_probe_test.cpp)

# SIGINT, SIGTERM and SIGKILL at pseudo-random points of train and experiment: reruns end bit-identical.
# Under the sanitizers (several times slower) with smaller budgets.
if(IMIN_SANITIZERS)
  set(imin_interruption_budget small)
endif()
add_test(NAME cli.interruption_loses_nothing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/interruption_test.sh $<TARGET_FILE:imin>
                 ${CMAKE_CURRENT_BINARY_DIR}/interruption ${imin_interruption_budget})
set_tests_properties(cli.interruption_loses_nothing PROPERTIES LABELS "cli;reliability" TIMEOUT 900 COST 1000)
