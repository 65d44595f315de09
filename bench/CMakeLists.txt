# Benchmarks: Google Benchmark binaries for micro measurements. They never run as tests; see README "Benchmarks".
find_package(benchmark REQUIRED)

add_executable(imin_micro_bench random_bench.cpp canonical_hash_bench.cpp)
target_link_libraries(imin_micro_bench PRIVATE imin::kernel benchmark::benchmark_main)
imin_target_defaults(imin_micro_bench)

# The kernel: throughput on real and synthetic scenarios, and SUNDIALS against a hand-fused RK4 loop.
add_executable(imin_kernel_bench kernel_bench.cpp integrator_bench.cpp)
target_include_directories(imin_kernel_bench PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
target_link_libraries(imin_kernel_bench PRIVATE imin::kernel_spec imin::kernel benchmark::benchmark_main)
imin_target_defaults(imin_kernel_bench)

# Policy inference: decisions per second, float32 and int16, batch 1 and 1,000.
add_executable(imin_nn_bench nn_bench.cpp)
target_link_libraries(imin_nn_bench PRIVATE imin::learner imin::nn benchmark::benchmark_main)
imin_target_defaults(imin_nn_bench)

# Training: one TRPO update at the paper's sizes (5,000 samples, 2 x 32), its parts, and policy rollouts.
add_executable(imin_learner_bench trpo_bench.cpp)
target_link_libraries(imin_learner_bench PRIVATE imin::learner imin::kernel_spec benchmark::benchmark_main)
imin_target_defaults(imin_learner_bench)

# The output side of `imin simulate`: rows formatted per second and run.log's digests (bench/simulate-end-to-end
# times the whole command).
add_executable(imin_output_bench output_bench.cpp)
target_link_libraries(imin_output_bench PRIVATE imin_app benchmark::benchmark_main)
imin_target_defaults(imin_output_bench)
