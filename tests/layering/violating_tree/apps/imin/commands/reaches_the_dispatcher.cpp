// Breaks the rule that a command never includes the dispatcher.
#include "command_line.hpp"
