// Negative control for layering.include_rules: hal/ is libc only.
#include <cstdint>
#include <vector>
