// Breaks the rule that learner/ never reaches the command line.
#include "formats/run_log.hpp"
