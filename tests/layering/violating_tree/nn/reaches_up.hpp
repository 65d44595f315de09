// Negative control for layering.include_rules: nn/ may not see the kernel.
#include "kernel/model.hpp"
