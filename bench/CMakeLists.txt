# Benchmarks: Google Benchmark binaries for micro measurements. They never run as tests; see README "Benchmarks".
find_package(benchmark REQUIRED)

add_executable(imin_micro_bench random_bench.cpp canonical_hash_bench.cpp)
target_link_libraries(imin_micro_bench PRIVATE imin::kernel benchmark::benchmark_main)
imin_target_defaults(imin_micro_bench)
