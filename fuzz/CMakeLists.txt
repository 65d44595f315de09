# fuzz/: every reader of user files behind one probe (built in every preset: the bad-input regression test uses
# it), and with the `fuzz` preset (clang, ASan + UBSan) one libFuzzer target per reader. tools/fuzz runs them.
add_library(imin_reader_probe STATIC reader_probe.cpp)
target_include_directories(imin_reader_probe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imin_reader_probe PUBLIC imin_formats)
imin_target_defaults(imin_reader_probe)

if(IMIN_BUILD_FUZZERS)
  add_custom_target(imin_fuzzers)
  set(imin_fuzz_readers
    cityflow_config cityflow_roadnet cityflow_flow signal_plan trajectory_csv model_file run_log
    training_checkpoint krauss_model_file train_log model_file_body training_checkpoint_body)
  foreach(name IN LISTS imin_fuzz_readers)
    add_executable(fuzz_${name} fuzz_target.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE IMIN_FUZZ_READER="${name}")
    target_link_libraries(fuzz_${name} PRIVATE imin_reader_probe)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    imin_target_defaults(fuzz_${name})
    add_dependencies(imin_fuzzers fuzz_${name})
  endforeach()
endif()
