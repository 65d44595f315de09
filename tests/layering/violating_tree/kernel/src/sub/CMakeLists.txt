# Negative control for layering.include_rules: a nested build file with unsafe floating-point flags.
target_compile_options(sub PRIVATE -ffp-contract=fast)
set_source_files_properties(x.cpp PROPERTIES COMPILE_OPTIONS "-funsafe-math-optimizations;-march=native")
