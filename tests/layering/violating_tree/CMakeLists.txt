# Negative control for layering.include_rules: every build file of a tree is read, and each flag below is refused.
cmake_minimum_required(VERSION 3.25)
add_compile_options(-O2 -ffast-math)  # the comment -fno-signed-zeros does not count, the flag before it does
add_subdirectory(kernel/src/sub)
