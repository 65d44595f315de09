// Breaks the rule that formats/ never includes a command.
#include "commands/train_command.hpp"
