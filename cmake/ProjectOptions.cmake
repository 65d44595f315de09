# Build settings every imin target shares: the determinism flags of docs/DETERMINISM.md and strict warnings.

# Determinism: no fused multiply-add contraction (it changes rounding between builds and machines), no fast-math,
# no -march=native. These apply to every translation unit of the tree, tests and benchmarks included.
add_compile_options(-ffp-contract=off -fno-fast-math)
# Eigen without its SIMD kernels, on every architecture: its matrix-product micro-kernels order the operations of
# each product differently for SSE2 and for NEON (and NEON's fuse them), so a trained network differed between
# x86-64 and aarch64 (tests/cross/). The scalar kernels are the same code everywhere. Measured cost on x86-64
# (bench/imin_learner_bench, medians): a GAIL iteration 325 -> 429 ms, a TRPO update 88 -> 134 ms; the nn/ and
# kernel code paths that matter for rollouts are our own and keep their SIMD.
add_compile_definitions(EIGEN_DONT_VECTORIZE)

# Eigen checks, where asserts are on, that nothing allocates while imin_test::AllocationGuard forbids it.
add_compile_definitions(EIGEN_RUNTIME_NO_MALLOC)

if(IMIN_SANITIZERS)
  list(JOIN IMIN_SANITIZERS "," imin_sanitizer_list)
  add_compile_options(-fsanitize=${imin_sanitizer_list} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${imin_sanitizer_list})
endif()

# Fuzzing: every translation unit gets libFuzzer's coverage instrumentation; fuzz/ links the fuzzer's main.
if(IMIN_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Applies the project's warning and language settings to one of our own targets (not to third-party code).
function(imin_target_defaults target)
  get_target_property(target_type ${target} TYPE)
  if(target_type STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_20)
  else()
    target_compile_features(${target} PUBLIC cxx_std_20)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow)
  endif()
endfunction()

# Under the sanitizers, code whose speed no test depends on (the tests' own code, the command line) compiles at -O0:
# half the build time of -O1, and the sanitizers see more; the libraries the tests exercise stay at -O1.
function(imin_sanitized_without_optimisation target)
  if(IMIN_SANITIZERS)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()
