# Negative control for layering.include_rules: the determinism flags are not applied, and -Ofast is.
set(CMAKE_CXX_FLAGS_RELEASE "-Ofast")
