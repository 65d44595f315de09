// Breaks the elementary/ rules: a leaf that reaches the kernel, and a clock.
#include "kernel/model.hpp"
#include <chrono>
