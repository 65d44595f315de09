// Negative control for layering.include_rules: each include below breaks one rule, and the check must say so.
#include <iostream>
#include <random>

#include "learner/trpo.hpp"

static std::uniform_real_distribution<double> forbidden;
